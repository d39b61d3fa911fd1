#include "response/frictional_cell.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "dem/contact_law_parts.hpp"
#include "response/cell_pairs.hpp"
#include "response/fire.hpp"

namespace gsr::response {

namespace {

// The contact records of the pairs, each with the history of the same pair (i, j) in
// `history` (both lists in (i, j) order), none for a pair not in it.
template <class History, class Copy>
std::vector<dem::ContactRecord> records_of(const std::vector<NearPair>& pairs, const History& history, Copy copy) {
  std::vector<dem::ContactRecord> out(pairs.size());
  auto h = history.begin();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    out[k].i = pairs[k].i;
    out[k].j = pairs[k].j;
    while (h != history.end() && (h->i < pairs[k].i || (h->i == pairs[k].i && h->j < pairs[k].j))) ++h;
    if (h != history.end() && h->i == pairs[k].i && h->j == pairs[k].j) copy(*h, out[k]);
  }
  return out;
}

std::vector<dem::ContactRecord> records_from_springs(const std::vector<NearPair>& pairs,
                                                     const std::vector<CellSpring>& springs) {
  return records_of(pairs, springs, [](const CellSpring& s, dem::ContactRecord& r) {
    r.touching = 1;
    r.xi = s.xi;
    r.sliding = s.sliding;
  });
}

// The law's forces and torques on every disc, each touching pair's spring advanced by the
// relative motion of its contact points at velocities (v, w) over dt (no dashpot: the
// records' damping is 0). A pair that opens loses its history.
struct Motion {
  std::vector<double> vx, vy, w;
};
void frictional_forces(const PeriodicCell& c, const std::vector<NearPair>& pairs, std::vector<dem::ContactRecord>& rec,
                       const dem::ContactCoefficients& law, const Motion& m, double dt, std::vector<double>& fx,
                       std::vector<double>& fy, std::vector<double>& tq) {
  std::fill(fx.begin(), fx.end(), 0.0);
  std::fill(fy.begin(), fy.end(), 0.0);
  std::fill(tq.begin(), tq.end(), 0.0);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const NearPair& p = pairs[k];
    const dem::PairGeometry<double> g =
        dem::pair_geometry(c.x[p.j] - c.x[p.i] + p.sx, c.y[p.j] - c.y[p.i] + p.sy, c.radius[p.i], c.radius[p.j]);
    dem::ContactRecord& r = rec[k];
    if (!(g.delta > 0.0)) {
      r.touching = 0, r.xi = 0.0, r.sliding = 0, r.vt_previous = 0.0;
      continue;
    }
    const dem::ContactForce f = dem::evaluate_contact(law, g.nx, g.ny, g.delta, c.radius[p.i], c.radius[p.j],
                                                      m.vx[p.j] - m.vx[p.i], m.vy[p.j] - m.vy[p.i], m.w[p.i],
                                                      m.w[p.j], dt, r);
    r.touching = 1;
    fx[p.j] += f.fx;
    fy[p.j] += f.fy;
    fx[p.i] -= f.fx;
    fy[p.i] -= f.fy;
    tq[p.i] += f.torque_i;
    tq[p.j] += f.torque_j;
  }
}

// The cell relaxed at fixed size to rest with its springs: FIRE (Bitzek et al. 2006) on
// positions and rotations, unit masses and I = R^2 / 2, in mass-weighted coordinates; the
// springs advance with each step's displacement. Until no disc has a force, or a torque /
// radius, above force_tolerance. Returns the steps taken (at most max_steps).
std::size_t minimise_frictional(PeriodicCell& c, const dem::ContactCoefficients& law, double force_tolerance,
                                std::size_t max_steps) {
  const std::size_t n = c.radius.size();
  const double r_min = *std::min_element(c.radius.begin(), c.radius.end());
  const double skin = 0.4 * r_min;
  // As the frictionless minimisation's; a uniform spin against z springs k_t <= k_n has
  // omega^2 = 4 z k_t (I = R^2 / 2), about 24 k_n at most, so omega dt_max <= 1.5 < 2.
  const double dt_max = 0.3 / std::sqrt(law.k_n);
  FireControl fire{dt_max};
  double dt_moved = 0.0;  // the last step's, 0 before any
  std::size_t steps = 0;
  Motion m{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  std::vector<double> fx(n), fy(n), tq(n), inertia(n);
  for (std::size_t i = 0; i < n; ++i) inertia[i] = 0.5 * c.radius[i] * c.radius[i];
  std::vector<double> x_ref(c.x), y_ref(c.y);
  std::vector<NearPair> pairs = near_pairs(c, skin);
  std::vector<dem::ContactRecord> rec = records_from_springs(pairs, c.springs);
  for (; steps < max_steps; ++steps) {
    frictional_forces(c, pairs, rec, law, m, dt_moved, fx, fy, tq);
    double largest = 0.0, power = 0.0, v2 = 0.0, f2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      largest = std::max({largest, std::fabs(fx[i]), std::fabs(fy[i]), std::fabs(tq[i]) / c.radius[i]});
      power += fx[i] * m.vx[i] + fy[i] * m.vy[i] + tq[i] * m.w[i];
      v2 += m.vx[i] * m.vx[i] + m.vy[i] * m.vy[i] + inertia[i] * m.w[i] * m.w[i];
      f2 += fx[i] * fx[i] + fy[i] * fy[i] + tq[i] * tq[i] / inertia[i];
    }
    if (largest <= force_tolerance) break;
    if (power > 0.0) {
      const double alpha = fire.alpha, mix = f2 > 0.0 ? alpha * std::sqrt(v2 / f2) : 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        m.vx[i] = (1.0 - alpha) * m.vx[i] + mix * fx[i];
        m.vy[i] = (1.0 - alpha) * m.vy[i] + mix * fy[i];
        m.w[i] = (1.0 - alpha) * m.w[i] + mix * tq[i] / inertia[i];
      }
      fire.after_downhill();
    } else {
      std::fill(m.vx.begin(), m.vx.end(), 0.0);
      std::fill(m.vy.begin(), m.vy.end(), 0.0);
      std::fill(m.w.begin(), m.w.end(), 0.0);
      fire.after_uphill();
    }
    double moved = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      m.vx[i] += fire.dt * fx[i];
      m.vy[i] += fire.dt * fy[i];
      m.w[i] += fire.dt * tq[i] / inertia[i];
      c.x[i] += fire.dt * m.vx[i];
      c.y[i] += fire.dt * m.vy[i];
      const double ddx = c.x[i] - x_ref[i], ddy = c.y[i] - y_ref[i];
      moved = std::max(moved, ddx * ddx + ddy * ddy);
    }
    dt_moved = fire.dt;
    if (moved > 0.25 * skin * skin) {
      for (std::size_t i = 0; i < n; ++i) {
        c.x[i] = wrap(c.x[i], c.width);
        c.y[i] = wrap(c.y[i], c.height);
      }
      std::copy(c.x.begin(), c.x.end(), x_ref.begin());
      std::copy(c.y.begin(), c.y.end(), y_ref.begin());
      std::vector<NearPair> rebuilt = near_pairs(c, skin);
      rec = records_of(rebuilt, rec, [](const dem::ContactRecord& old, dem::ContactRecord& r) { r = old; });
      pairs = std::move(rebuilt);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    c.x[i] = wrap(c.x[i], c.width);
    c.y[i] = wrap(c.y[i], c.height);
  }
  // The springs of the pairs touching now (the last evaluation's state).
  c.springs.clear();
  for (const dem::ContactRecord& r : rec)
    if (r.touching) c.springs.push_back({r.i, r.j, r.xi, r.sliding});
  return steps;
}

}  // namespace

PeriodicCell compress_frictional_cell(const std::vector<double>& radius, const dem::ContactCoefficients& law,
                                      const FrictionalCompressionOptions& o, std::uint64_t seed) {
  check_cell_inputs(radius, law, o.pressure);
  if (!(law.k_t <= law.k_n))
    throw Error::input("the frictional periodic cell's time step assumes k_t <= k_n",
                       {.key = "contact.kt_over_kn", .value = std::to_string(law.k_t / law.k_n), .expected = "<= 1"});
  // The FIRE step moves the discs by dt v: the rectangle rule's spring advance, dt v_t, is
  // that displacement; the trapezoid's, which keeps v_t of the step before, is not.
  if (law.tangential_spring != dem::TangentialSpring::rectangle)
    throw Error::input("the frictional periodic cell advances its springs by the rectangle rule only",
                       {.key = "contact.tangential_spring", .expected = "rectangle"});
  PeriodicCell c;
  const double disc_area = random_cell(c, radius, o.initial_solid_fraction, seed);
  double d_sum = 0.0;
  for (double r : radius) d_sum += 2.0 * r;
  const double tolerance = o.force_tolerance * o.pressure * d_sum / double(radius.size());
  std::size_t budget = o.max_steps;
  const auto relax = [&] {
    const std::size_t used = minimise_frictional(c, law, tolerance, budget);
    if (used >= budget) throw Error::internal("frictional periodic cell: the compression did not converge within its step budget");
    budget -= used;
  };
  const auto pressure_at = [&](double phi) {
    resize(c, disc_area, phi);
    relax();
    return cell_pressure(c, law);
  };
  // Shrink while the cell carries nothing (a pressure below a thousandth of the target);
  // then secant steps on the pressure, no longer than jamming_step, from the last two sizes
  // (from the last size that carried nothing, taken as the jamming point, when the secant
  // is not positive: friction makes the pressure depend on the path). First to the
  // pressure plus the unloading margin, then back down to it: on unloading the contacts
  // stick, so those that slid during the compression move inside their Coulomb cones.
  double phi = o.initial_solid_fraction, p = pressure_at(phi);
  double phi_before = phi, p_before = p, phi_unjammed = phi;
  const double carries = 1e-3 * o.pressure;
  int iteration = 0;
  for (const double target : {o.pressure * (1.0 + o.unloading), o.pressure})
    for (; std::fabs(p / target - 1.0) > o.pressure_tolerance; ++iteration) {
      if (iteration == 400) throw Error::internal("frictional periodic cell: the pressure did not converge in 400 resizes");
      double next = phi + o.jamming_step;
      if (p > carries) {
        double slope = (p - p_before) / (phi - phi_before);
        if (!(slope > 0.0 && std::isfinite(slope))) slope = phi > phi_unjammed ? p / (phi - phi_unjammed) : 0.0;
        const double move = slope > 0.0 ? std::clamp((target - p) / slope, -o.jamming_step, o.jamming_step)
                                        : std::copysign(0.1 * o.jamming_step, target - p);
        next = phi + (std::fabs(move) > 1e-9 ? move : std::copysign(1e-9, target - p));
      } else {
        phi_unjammed = phi;
      }
      phi_before = phi, p_before = p;
      phi = next;
      if (phi > 0.95) throw Error::internal("frictional periodic cell: no solid fraction below 0.95 reaches the pressure");
      p = pressure_at(phi);
    }
  c.rattlers_removed = remove_rattlers(c, 2);
  relax();
  return c;
}

CellBalance cell_balance(const PeriodicCell& cell, const dem::ContactCoefficients& law) {
  const std::size_t n = cell.radius.size();
  const double r_min = *std::min_element(cell.radius.begin(), cell.radius.end());
  const std::vector<NearPair> pairs = near_pairs(cell, 0.2 * r_min);
  std::vector<dem::ContactRecord> rec = records_from_springs(pairs, cell.springs);
  CellBalance b;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (!rec[k].touching) continue;
    const NearPair& p = pairs[k];
    const dem::PairGeometry<double> g = dem::pair_geometry(cell.x[p.j] - cell.x[p.i] + p.sx,
                                                           cell.y[p.j] - cell.y[p.i] + p.sy, cell.radius[p.i], cell.radius[p.j]);
    if (!(g.delta > 0.0)) continue;
    const double f_n = dem::elastic_normal_force(law, g.delta, cell.radius[p.i], cell.radius[p.j]);
    const double f_t = dem::tangential_stiffness(law, g.delta, cell.radius[p.i], cell.radius[p.j]) * std::fabs(rec[k].xi);
    if (law.mu > 0.0) b.max_coulomb_ratio = std::max(b.max_coulomb_ratio, f_t / (law.mu * f_n));
  }
  const Motion still{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  std::vector<double> fx(n), fy(n), tq(n);
  frictional_forces(cell, pairs, rec, law, still, 0.0, fx, fy, tq);
  for (std::size_t i = 0; i < n; ++i)
    b.max_force = std::max({b.max_force, std::fabs(fx[i]), std::fabs(fy[i]), std::fabs(tq[i]) / cell.radius[i]});
  return b;
}

}  // namespace gsr::response
