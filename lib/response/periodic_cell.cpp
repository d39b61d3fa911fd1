#include "response/periodic_cell.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/rng.hpp"
#include "dem/contact_law.hpp"
#include "dem/contact_law_parts.hpp"
#include "response/affine_strain.hpp"
#include "response/cell_pairs.hpp"
#include "response/fire.hpp"
#include "response/frictional_cell.hpp"
#include "response/sparse_lu.hpp"
#include "response/static_network.hpp"

namespace gsr::response {

namespace {

// The elastic normal forces of the law on every disc (no friction, no dashpot).
void normal_forces(const PeriodicCell& c, const std::vector<NearPair>& pairs, const dem::ContactCoefficients& law,
                   std::vector<double>& fx, std::vector<double>& fy) {
  std::fill(fx.begin(), fx.end(), 0.0);
  std::fill(fy.begin(), fy.end(), 0.0);
  for (const NearPair& p : pairs) {
    const dem::PairGeometry<double> g =
        dem::pair_geometry(c.x[p.j] - c.x[p.i] + p.sx, c.y[p.j] - c.y[p.i] + p.sy, c.radius[p.i], c.radius[p.j]);
    if (!(g.delta > 0.0)) continue;
    const double f = dem::elastic_normal_force(law, g.delta, c.radius[p.i], c.radius[p.j]);
    fx[p.j] += f * g.nx;
    fy[p.j] += f * g.ny;
    fx[p.i] -= f * g.nx;
    fy[p.i] -= f * g.ny;
  }
}

// The elastic energy of the cell at fixed size minimised by FIRE (unit masses): until no
// disc has a force above force_tolerance. The neighbour list is rebuilt when a disc has
// moved half its skin. Returns the steps taken (at most max_steps).
std::size_t minimise(PeriodicCell& c, const dem::ContactCoefficients& law, double force_tolerance,
                     std::size_t max_steps) {
  const std::size_t n = c.radius.size();
  const double r_min = *std::min_element(c.radius.begin(), c.radius.end());
  const double skin = 0.4 * r_min;
  const double dt_max = 0.3 / std::sqrt(law.k_n);  // omega_max about sqrt(12 k_n): stable below 2 / omega
  FireControl fire{dt_max};
  std::size_t steps = 0;
  std::vector<double> vx(n), vy(n), fx(n), fy(n);  // zeros
  std::vector<double> x_ref(c.x), y_ref(c.y);  // positions at the last neighbour-list build
  std::vector<NearPair> pairs = near_pairs(c, skin);
  for (; steps < max_steps; ++steps) {
    normal_forces(c, pairs, law, fx, fy);
    double largest = 0.0, power = 0.0, v2 = 0.0, f2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      largest = std::max(largest, std::max(std::fabs(fx[i]), std::fabs(fy[i])));
      power += fx[i] * vx[i] + fy[i] * vy[i];
      v2 += vx[i] * vx[i] + vy[i] * vy[i];
      f2 += fx[i] * fx[i] + fy[i] * fy[i];
    }
    if (largest <= force_tolerance) break;
    if (power > 0.0) {
      const double alpha = fire.alpha, mix = f2 > 0.0 ? alpha * std::sqrt(v2 / f2) : 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        vx[i] = (1.0 - alpha) * vx[i] + mix * fx[i];
        vy[i] = (1.0 - alpha) * vy[i] + mix * fy[i];
      }
      fire.after_downhill();
    } else {
      std::fill(vx.begin(), vx.end(), 0.0);
      std::fill(vy.begin(), vy.end(), 0.0);
      fire.after_uphill();
    }
    double moved = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      vx[i] += fire.dt * fx[i];
      vy[i] += fire.dt * fy[i];
      c.x[i] += fire.dt * vx[i];
      c.y[i] += fire.dt * vy[i];
      const double ddx = c.x[i] - x_ref[i], ddy = c.y[i] - y_ref[i];
      moved = std::max(moved, ddx * ddx + ddy * ddy);
    }
    if (moved > 0.25 * skin * skin) {
      for (std::size_t i = 0; i < n; ++i) {
        c.x[i] = wrap(c.x[i], c.width);
        c.y[i] = wrap(c.y[i], c.height);
      }
      std::copy(c.x.begin(), c.x.end(), x_ref.begin());
      std::copy(c.y.begin(), c.y.end(), y_ref.begin());
      pairs = near_pairs(c, skin);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    c.x[i] = wrap(c.x[i], c.width);
    c.y[i] = wrap(c.y[i], c.height);
  }
  return steps;
}

// A snapshot of the cell (all discs mobile, at rest, with the cell's springs), its candidate pairs
// those within a fifth of the smallest radius of touching; shift_y: each pair's y shift.
dem::EngineSnapshot snapshot_of(const PeriodicCell& c, std::vector<double>& shift_y) {
  const std::size_t n = c.radius.size();
  dem::EngineSnapshot s;
  s.width = c.width;
  s.radius = c.radius;
  s.fixed.assign(n, 0);
  for (int k = 0; k < 4; ++k) {
    s.x[k].assign(n, 0.0);
    s.y[k].assign(n, 0.0);
    s.theta[k].assign(n, 0.0);
  }
  s.x[0] = c.x;
  s.y[0] = c.y;
  s.fx.assign(n, 0.0);
  s.fy.assign(n, 0.0);
  s.torque.assign(n, 0.0);
  s.external_fx.assign(n, 0.0);
  s.external_fy.assign(n, 0.0);
  s.x_ref = c.x;
  s.y_ref = c.y;
  const double r_min = *std::min_element(c.radius.begin(), c.radius.end());
  shift_y.clear();
  auto spring = c.springs.begin();  // both lists in (i, j) order
  for (const NearPair& p : near_pairs(c, 0.2 * r_min)) {
    dem::ContactRecord r;
    r.i = p.i;
    r.j = p.j;
    r.shift = p.sx;
    const dem::PairGeometry<double> g =
        dem::pair_geometry(c.x[p.j] - c.x[p.i] + p.sx, c.y[p.j] - c.y[p.i] + p.sy, c.radius[p.i], c.radius[p.j]);
    r.touching = g.delta > 0.0 ? 1 : 0;
    while (spring != c.springs.end() && (spring->i < p.i || (spring->i == p.i && spring->j < p.j))) ++spring;
    if (r.touching && spring != c.springs.end() && spring->i == p.i && spring->j == p.j) {
      r.xi = spring->xi;
      r.sliding = spring->sliding;
    }
    s.touching += r.touching;
    s.pairs.push_back(r);
    shift_y.push_back(p.sy);
  }
  return s;
}

// The network of the snapshot relaxed to static equilibrium with nothing applied; the
// Love-Weber stress of the whole cell (area given) at that state. s takes the relaxed state.
Stress relaxed_stress(dem::EngineSnapshot& s, const std::vector<double>& shift_y, const dem::EngineParams& model,
                      double area, double tolerance, PolishRecord& record) {
  const StaticNetwork net(s, model, shift_y);
  const std::vector<double> none(s.radius.size(), 0.0);
  Stress sigma;
  const StaticState st = relax_network(net, none, none, tolerance, record, [&](std::size_t, const ContactArm& a) {
    sigma.xx -= a.fx * a.lx / area;
    sigma.zz -= a.fy * a.ly / area;
    sigma.xz -= 0.5 * (a.fx * a.ly + a.fy * a.lx) / area;
  });
  net.write_back(st, none, none, s);
  return sigma;
}

}  // namespace

double cell_pressure(const PeriodicCell& c, const dem::ContactCoefficients& law) {
  const double r_min = *std::min_element(c.radius.begin(), c.radius.end());
  double virial = 0.0;  // sum of f l over contacts, compressive
  for (const NearPair& p : near_pairs(c, 0.2 * r_min)) {
    const dem::PairGeometry<double> g =
        dem::pair_geometry(c.x[p.j] - c.x[p.i] + p.sx, c.y[p.j] - c.y[p.i] + p.sy, c.radius[p.i], c.radius[p.j]);
    if (g.delta > 0.0) virial += dem::elastic_normal_force(law, g.delta, c.radius[p.i], c.radius[p.j]) * g.distance;
  }
  return virial / (2.0 * c.width * c.height);
}

PeriodicCell compress_cell(const std::vector<double>& radius, const dem::ContactCoefficients& law,
                           const CompressionOptions& o, std::uint64_t seed) {
  check_cell_inputs(radius, law, o.pressure);
  PeriodicCell c;
  const double disc_area = random_cell(c, radius, o.initial_solid_fraction, seed);
  double d_sum = 0.0;
  for (double r : radius) d_sum += 2.0 * r;
  const double d_mean = d_sum / double(radius.size());
  const double tolerance = o.force_tolerance * o.pressure * d_mean;
  std::size_t budget = o.max_steps;
  const auto pressure_at = [&](double phi) {
    resize(c, disc_area, phi);
    const std::size_t used = minimise(c, law, tolerance, budget);
    if (used >= budget) throw Error::internal("periodic cell: the compression did not converge within its step budget");
    budget -= used;
    return cell_pressure(c, law);
  };
  // Bracket the target in solid fraction, then regula falsi (Illinois) on the pressure.
  double phi = o.initial_solid_fraction, p = pressure_at(phi);
  double lo = phi, p_lo = p, hi = phi, p_hi = p;
  while (p < o.pressure) {
    lo = phi, p_lo = p;
    phi += 0.005;
    if (phi > 0.95) throw Error::internal("periodic cell: no solid fraction below 0.95 reaches the pressure");
    p = pressure_at(phi);
    hi = phi, p_hi = p;
  }
  while (p_lo > o.pressure) {
    hi = lo, p_hi = p_lo;
    lo -= 0.005;
    p_lo = pressure_at(lo);
    phi = lo, p = p_lo;
  }
  int side = 0;  // the end kept last time (Illinois: halve its residual if kept twice)
  for (int iteration = 0; std::fabs(p / o.pressure - 1.0) > o.pressure_tolerance; ++iteration) {
    if (iteration == 200) throw Error::internal("periodic cell: the pressure did not converge in 200 resizes");
    const double r_lo = p_lo - o.pressure, r_hi = p_hi - o.pressure;
    phi = (lo * r_hi - hi * r_lo) / (r_hi - r_lo);
    p = pressure_at(phi);
    if (p < o.pressure) {
      lo = phi, p_lo = p;
      if (side == -1) p_hi = o.pressure + 0.5 * (p_hi - o.pressure);
      side = -1;
    } else {
      hi = phi, p_hi = p;
      if (side == 1) p_lo = o.pressure + 0.5 * (p_lo - o.pressure);
      side = 1;
    }
  }
  // Without its rattlers, relaxed again: they carried nothing but the tolerance's forces.
  // (A frictionless packing loads no disc with fewer than 3 contacts: such a disc's contacts
  // carry forces of the order of the tolerance, which the measuring strain would open.)
  c.rattlers_removed = remove_rattlers(c, 3);
  const std::size_t used = minimise(c, law, tolerance, budget);
  if (used >= budget) throw Error::internal("periodic cell: the compression did not converge within its step budget");
  return c;
}

CellStiffness periodic_cell_stiffness(const PeriodicCell& cell, const dem::EngineParams& model_in, double strain,
                                      double polish_tolerance) {
  dem::EngineParams model = model_in;
  model.gravity = 0.0;
  CellStiffness out;
  std::vector<double> shift_y;
  dem::EngineSnapshot ref = snapshot_of(cell, shift_y);
  const std::size_t n = cell.radius.size();
  const double area = cell.width * cell.height;
  // One disc held (the first with the most contacts): it fixes the rigid translations of
  // the network, which would leave the Jacobian singular to round-off. The forces on it
  // are balanced at the solution (they sum to zero over the cell); its rotation is held
  // too, so its torque is not (with friction its springs then carry an error of order 1 / N).
  std::vector<std::size_t> degree(n, 0);
  for (const dem::ContactRecord& p : ref.pairs)
    if (p.touching) ++degree[p.i], ++degree[p.j];
  ref.fixed[static_cast<std::size_t>(std::max_element(degree.begin(), degree.end()) - degree.begin())] = 1;
  PolishRecord record;
  const Stress s0 = relaxed_stress(ref, shift_y, model, area, polish_tolerance, record);
  out.pressure = -0.5 * (s0.xx + s0.zz);
  std::vector<std::uint8_t> touched(n, 0);
  for (const dem::ContactRecord& p : ref.pairs)
    if (p.touching) ++out.contacts, touched[p.i] = touched[p.j] = 1;
  out.z = 2.0 * double(out.contacts) / double(n);
  out.rattlers = n - static_cast<std::size_t>(std::count(touched.begin(), touched.end(), 1));
  const auto stress = [&](const Strain& e) {
    std::vector<double> sy;
    dem::EngineSnapshot s = affinely_strained(ref, shift_y, 0.5 * cell.width, 0.5 * cell.height, e, sy);
    return relaxed_stress(s, sy, model, area * (1.0 + e.xx) * (1.0 + e.zz), polish_tolerance, record);
  };
  store_measurement(out, central_constants(stress, strain), record);
  return out;
}

dem::EngineSnapshot clamped_slab_of(const PeriodicCell& cell) {
  std::vector<double> shift_y;
  const dem::EngineSnapshot all = snapshot_of(cell, shift_y);
  dem::EngineSnapshot slab = all;
  slab.pairs.clear();
  slab.touching = 0;
  for (std::size_t k = 0; k < all.pairs.size(); ++k)
    if (shift_y[k] == 0.0) {
      slab.pairs.push_back(all.pairs[k]);
      slab.touching += all.pairs[k].touching;
    }
  const double d_max = 2.0 * *std::max_element(cell.radius.begin(), cell.radius.end());
  for (std::size_t i = 0; i < cell.radius.size(); ++i)
    slab.fixed[i] = cell.y[i] < d_max || cell.y[i] >= cell.height - d_max;
  return slab;
}

ClampTest clamp_test(const dem::EngineSnapshot& packing, const dem::EngineParams& model, std::uint64_t seed,
                     bool frictional_cell) {
  ClampTest t;
  std::vector<double> radius;
  double weight = 0.0;
  for (std::size_t i = 0; i < packing.radius.size(); ++i)
    if (!packing.fixed[i]) {
      radius.push_back(packing.radius[i]);
      weight += model.density * dem::pi * packing.radius[i] * packing.radius[i] * model.gravity;
    }
  t.unit = weight / packing.width;
  t.layer = network_stiffness(packing, model);
  t.layer_band = network_stiffness_profile(packing, model, 1).bands.at(0);
  dem::EngineParams weightless = model;
  weightless.gravity = 0.0;
  t.frictional_cell = frictional_cell;
  // A frictional cell keeps discs on 2 contacts, and its static network can be singular
  // under a measuring strain (a disc or a group left free, for instance by contacts that
  // slide). Such a cell is drawn again (another random start), at most twice, and the
  // redraws are counted.
  for (;; ++t.cell_redraws) {
    const std::uint64_t cell_seed = seed + 0x9E3779B97F4A7C15ull * t.cell_redraws;
    const PeriodicCell cell = frictional_cell
                                  ? compress_frictional_cell(radius, model.contact, {.pressure = 0.5 * t.unit}, cell_seed)
                                  : compress_cell(radius, model.contact, {.pressure = 0.5 * t.unit}, cell_seed);
    double cell_area = 0.0;
    for (double r : cell.radius) cell_area += dem::pi * r * r;
    t.cell_solid_fraction = cell_area / (cell.width * cell.height);
    t.cell_discs = cell.radius.size();
    t.cell_rattlers_removed = cell.rattlers_removed;
    try {
      t.cell = periodic_cell_stiffness(cell, weightless);
      const dem::EngineSnapshot slab = clamped_slab_of(cell);
      t.cell_slab = network_stiffness(slab, weightless);
      t.cell_slab_band = network_stiffness_profile(slab, weightless, 1).bands.at(0);
      break;
    } catch (const SingularNetwork&) {
      if (!frictional_cell || t.cell_redraws == 2) throw;
    }
  }
  return t;
}

std::vector<ClampTest> clamp_tests(const std::vector<ClampTestInput>& inputs, unsigned threads) {
  std::vector<ClampTest> results(inputs.size());
  parallel_for(inputs.size(), threads, [&](std::size_t k) {
    try {
      results[k] = clamp_test(inputs[k].packing, inputs[k].model, inputs[k].seed, inputs[k].frictional_cell);
    } catch (const Error& e) {
      if (e.exit_code() != 2 && e.context().file.empty())  // which packing failed
        throw Error::internal(inputs[k].file + ": " + e.message());
      if (e.exit_code() != 2 || !e.context().file.empty()) throw;
      ErrorContext where = e.context();
      where.file = inputs[k].file;
      throw Error::input(e.message(), where);
    }
  });
  return results;
}

}  // namespace gsr::response
