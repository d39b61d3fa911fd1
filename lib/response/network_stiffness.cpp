#include "response/network_stiffness.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "response/affine_strain.hpp"
#include "response/overload.hpp"
#include "response/static_network.hpp"

namespace gsr::response {

namespace {

// x of the 3 x 3 system a x = b (Cramer's rule: the systems here are small and well posed).
std::array<double, 3> solve3(const std::array<std::array<double, 3>, 3>& a, const std::array<double, 3>& b) {
  const auto det = [](const std::array<std::array<double, 3>, 3>& m) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det(a);
  std::array<double, 3> x{};
  for (int c = 0; c < 3; ++c) {
    auto m = a;
    for (int r = 0; r < 3; ++r) m[r][c] = b[r];
    x[c] = det(m) / d;
  }
  return x;
}

// The layer of the reference and its clamps: the mobile grains' extent, their mean
// diameter, and the grains held (the bottom line and the layers within clamp_over_d mean
// diameters of the bottom or the top).
struct ClampedSlab {
  double y_bottom = 0, y_top = 0, d = 0, free_lo = 0, free_hi = 0, y_mid = 0;
  std::vector<std::uint8_t> clamped;
  std::size_t free_grains = 0;
};
ClampedSlab clamped_slab(const dem::EngineSnapshot& r, double clamp_over_d) {
  ClampedSlab slab;
  const std::size_t n = r.radius.size();
  slab.y_bottom = std::numeric_limits<double>::infinity();
  slab.y_top = -slab.y_bottom;
  double d_sum = 0.0;
  std::size_t mobile = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!r.fixed[i]) {
      slab.y_bottom = std::min(slab.y_bottom, r.y[0][i] - r.radius[i]);
      slab.y_top = std::max(slab.y_top, r.y[0][i] + r.radius[i]);
      d_sum += 2.0 * r.radius[i];
      ++mobile;
    }
  if (mobile == 0) throw Error::input("no mobile grain", {.key = "engine/fixed", .expected = "a packing"});
  slab.d = d_sum / double(mobile);
  slab.free_lo = slab.y_bottom + clamp_over_d * slab.d;
  slab.free_hi = slab.y_top - clamp_over_d * slab.d;
  slab.y_mid = 0.5 * (slab.y_bottom + slab.y_top);
  slab.clamped.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    slab.clamped[i] = r.fixed[i] || r.y[0][i] <= slab.free_lo || r.y[0][i] >= slab.free_hi;
    slab.free_grains += !slab.clamped[i];
  }
  return slab;
}

// The reference strained by e through the clamps and relaxed to static equilibrium on its
// network; visit(pair index in the reference, arm) for every network contact. Returns the
// relaxed state (positions of every disc).
StaticState relax_strained(const Reference& ref, const ClampedSlab& slab, const Strain& e, const StiffnessOptions& o,
                           PolishRecord& record, const std::function<void(std::size_t, const ContactArm&)>& visit) {
  std::vector<double> no_shift_y;
  dem::EngineSnapshot s = affinely_strained(ref.snapshot, {}, 0.0, slab.y_mid, e, no_shift_y);
  for (std::size_t i = 0; i < s.radius.size(); ++i) s.fixed[i] = slab.clamped[i];
  const StaticNetwork net(s, ref.model);
  return relax_network(net, s.external_fx, s.external_fy, o.polish_tolerance_over_weight * ref.mean_weight, record,
                       visit);
}

}  // namespace

NetworkStiffness network_stiffness(const dem::EngineSnapshot& packing, const dem::EngineParams& model,
                                   const StiffnessOptions& o) {
  const Reference ref = make_reference(packing, model, o.polish_tolerance_over_weight);
  const dem::EngineSnapshot& r = ref.snapshot;
  const ClampedSlab slab = clamped_slab(r, o.clamp_over_d);
  const double band_lo = slab.free_lo + o.margin_over_d * slab.d, band_hi = slab.free_hi - o.margin_over_d * slab.d;
  if (!(band_hi > band_lo))
    throw Error::input("layer too thin for the stiffness measurement",
                       {.key = "layer thickness / mean diameter",
                        .value = std::to_string((slab.y_top - slab.y_bottom) / slab.d),
                        .expected = "more than " + std::to_string(2.0 * (o.clamp_over_d + o.margin_over_d)) +
                                    " mean diameters"});
  NetworkStiffness out;
  out.free_grains = slab.free_grains;
  // The measured contacts: midpoint inside the band, in the reference.
  std::vector<std::uint8_t> measured(r.pairs.size(), 0);
  for (std::size_t k = 0; k < r.pairs.size(); ++k) {
    const dem::ContactRecord& p = r.pairs[k];
    const double mid = 0.5 * (r.y[0][p.i] + r.y[0][p.j]);
    measured[k] = p.touching && mid > band_lo && mid < band_hi;
  }

  PolishRecord record;
  const auto stress = [&](const Strain& e) {
    Stress sigma;
    std::size_t counted = 0;
    const double area = r.width * (1.0 + e.xx) * (band_hi - band_lo) * (1.0 + e.zz);  // strained
    relax_strained(ref, slab, e, o, record, [&](std::size_t pair, const ContactArm& a) {
      if (!measured[pair]) return;
      ++counted;
      sigma.xx -= a.fx * a.lx / area;
      sigma.zz -= a.fy * a.ly / area;
      sigma.xz -= 0.5 * (a.fx * a.ly + a.fy * a.lx) / area;
    });
    out.measured_contacts = counted;
    out.measured_area = area;
    return sigma;
  };
  store_measurement(out, central_constants(stress, o.strain), record);
  return out;
}

StiffnessProfile network_stiffness_profile(const dem::EngineSnapshot& packing, const dem::EngineParams& model,
                                           int bands, const StiffnessOptions& o) {
  if (bands < 1) throw Error::input("no band", {.key = "--bands", .value = std::to_string(bands), .expected = ">= 1"});
  const Reference ref = make_reference(packing, model, o.polish_tolerance_over_weight);
  const dem::EngineSnapshot& r = ref.snapshot;
  const std::size_t n = r.radius.size();
  const ClampedSlab slab = clamped_slab(r, o.clamp_over_d);
  const double lo = slab.free_lo + o.margin_over_d * slab.d, hi = slab.free_hi - o.margin_over_d * slab.d;
  const double band_height = (hi - lo) / bands;
  if (!(band_height >= 2.0 * slab.d))
    throw Error::input("bands too thin for the stiffness profile",
                       {.key = "--bands", .value = std::to_string(bands),
                        .expected = "bands at least 2 mean diameters high (" + std::to_string((hi - lo) / slab.d) +
                                    " mean diameters to share)"});
  const auto band_of = [&](double y) {
    const double b = std::floor((y - lo) / band_height);
    return b >= 0 && b < bands ? static_cast<int>(b) : -1;
  };
  StiffnessProfile out;
  out.y_bottom = slab.y_bottom;
  out.y_top = slab.y_top;
  out.bands.resize(static_cast<std::size_t>(bands));
  for (int b = 0; b < bands; ++b) {
    out.bands[b].y_lo = lo + b * band_height;
    out.bands[b].y_hi = lo + (b + 1) * band_height;
  }
  // In the reference, once: the band of every free grain (-1: none) and of every touching
  // pair (by its midpoint), and each band's mean grain position (the fits' origin).
  std::vector<int> grain_band(n, -1), pair_band(r.pairs.size(), -1);
  std::vector<double> mean_x(bands, 0.0), mean_y(bands, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (slab.clamped[i] || (grain_band[i] = band_of(r.y[0][i])) < 0) continue;
    BandStiffness& band = out.bands[grain_band[i]];
    ++band.grains;
    mean_x[grain_band[i]] += r.x[0][i];
    mean_y[grain_band[i]] += r.y[0][i];
  }
  for (int b = 0; b < bands; ++b) {
    mean_x[b] /= double(out.bands[b].grains);
    mean_y[b] /= double(out.bands[b].grains);
  }
  for (std::size_t k = 0; k < r.pairs.size(); ++k) {
    const dem::ContactRecord& p = r.pairs[k];
    if (p.touching && (pair_band[k] = band_of(0.5 * (r.y[0][p.i] + r.y[0][p.j]))) >= 0) ++out.bands[pair_band[k]].contacts;
  }

  // Per band, for one imposed strain: its stress (xx, zz, xz) and its strain (xx, zz, shear).
  using Triple = std::array<double, 3>;
  PolishRecord record;
  const auto measure = [&](const Strain& e, std::vector<Triple>& stress, std::vector<Triple>& strain) {
    stress.assign(bands, Triple{});
    const double area = r.width * (1.0 + e.xx) * band_height * (1.0 + e.zz);  // strained
    const StaticState st = relax_strained(ref, slab, e, o, record, [&](std::size_t pair, const ContactArm& a) {
      const int b = pair_band[pair];
      if (b < 0) return;
      stress[b][0] -= a.fx * a.lx / area;
      stress[b][1] -= a.fy * a.ly / area;
      stress[b][2] -= 0.5 * (a.fx * a.ly + a.fy * a.lx) / area;
    });
    // The affine fit u = G (x, y) + t of each band's free grains, about their mean position.
    std::vector<std::array<std::array<double, 3>, 3>> normal(bands, std::array<std::array<double, 3>, 3>{});
    std::vector<Triple> bx(bands, Triple{}), by(bands, Triple{});
    for (std::size_t i = 0; i < n; ++i) {
      const int b = grain_band[i];
      if (b < 0) continue;
      const Triple row{r.x[0][i] - mean_x[b], r.y[0][i] - mean_y[b], 1.0};
      const double ux = st.x[i] - r.x[0][i], uy = st.y[i] - r.y[0][i];
      for (int p2 = 0; p2 < 3; ++p2) {
        for (int q = 0; q < 3; ++q) normal[b][p2][q] += row[p2] * row[q];
        bx[b][p2] += row[p2] * ux;
        by[b][p2] += row[p2] * uy;
      }
    }
    strain.assign(bands, Triple{});
    for (int b = 0; b < bands; ++b) {
      const Triple gx = solve3(normal[b], bx[b]), gy = solve3(normal[b], by[b]);  // (d/dx, d/dy, mean) of ux, uy
      strain[b] = {gx[0], gy[1], gx[1] + gy[0]};
    }
  };
  const double e = o.strain;
  const Strain cases[3] = {{e, 0, 0}, {0, e, 0}, {0, 0, e}};
  std::vector<std::array<Triple, 3>> S(bands), E(bands);  // per band, per case: stress, strain
  for (int c = 0; c < 3; ++c) {
    std::vector<Triple> sp, ep, sm, em;
    measure(cases[c], sp, ep);
    measure({-cases[c].xx, -cases[c].zz, -cases[c].shear}, sm, em);
    for (int b = 0; b < bands; ++b)
      for (int k = 0; k < 3; ++k) {
        S[b][c][k] = 0.5 * (sp[b][k] - sm[b][k]);
        E[b][c][k] = 0.5 * (ep[b][k] - em[b][k]);
      }
  }
  for (int b = 0; b < bands; ++b) {
    // C E = S column by column: for each stress component k, row k of C solves E^T c_k = s_k.
    std::array<std::array<double, 3>, 3> et{};
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) et[c][k] = E[b][c][k];
    Triple row[3];
    for (int k = 0; k < 3; ++k) row[k] = solve3(et, {S[b][0][k], S[b][1][k], S[b][2][k]});
    BandStiffness& o2 = out.bands[b];
    o2.c11 = row[0][0];
    o2.c13 = row[0][1];
    o2.c31 = row[1][0];
    o2.c33 = row[1][1];
    o2.c55 = row[2][2];
    o2.zz_strain = E[b][1][1] / e;
  }
  out.converged = record.converged;
  out.max_at_coulomb = record.max_at_coulomb;
  out.max_opened = record.max_opened;
  return out;
}

NetworkStiffness network_stiffness_of_half(const dem::EngineSnapshot& packing, const dem::EngineParams& model,
                                           bool upper, const StiffnessOptions& options) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < packing.radius.size(); ++i)
    if (!packing.fixed[i]) lo = std::min(lo, packing.y[0][i]), hi = std::max(hi, packing.y[0][i]);
  const double middle = 0.5 * (lo + hi);
  dem::EngineSnapshot half = packing;
  for (std::size_t i = 0; i < half.radius.size(); ++i)
    if (upper ? half.y[0][i] < middle : half.y[0][i] > middle) half.fixed[i] = 1;
  return network_stiffness(half, model, options);
}

namespace {

// A part measured, or the bad-input error (a layer too thin for the clamps) as its reason.
MeasuredPart measured_part(const std::function<NetworkStiffness()>& measure) {
  MeasuredPart m;
  try {
    m.stiffness = measure();
    m.measured = true;
  } catch (const Error& e) {
    if (e.exit_code() != 2) throw;
    m.not_measured = e.what();
  }
  return m;
}

}  // namespace

PackingStiffness measure_packing_stiffness(const dem::EngineSnapshot& packing, const dem::EngineParams& model,
                                           int bands, const StiffnessOptions& options) {
  PackingStiffness r;
  r.bands = bands;
  r.options = options;
  double weight = 0.0;
  for (std::size_t i = 0; i < packing.radius.size(); ++i)
    if (!packing.fixed[i]) weight += model.density * dem::pi * packing.radius[i] * packing.radius[i] * model.gravity;
  r.pressure = weight / packing.width;
  if (bands > 0) {
    r.profile = network_stiffness_profile(packing, model, bands, options);
    return r;
  }
  r.whole = measured_part([&] { return network_stiffness(packing, model, options); });
  if (!r.whole.measured) return r;
  r.lower_half = measured_part([&] { return network_stiffness_of_half(packing, model, false, options); });
  r.upper_half = measured_part([&] { return network_stiffness_of_half(packing, model, true, options); });
  return r;
}

}  // namespace gsr::response
