#include "response/network_stiffness.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "response/overload.hpp"
#include "response/static_network.hpp"

namespace gsr::response {

namespace {

struct Strain {
  double xx = 0, zz = 0, shear = 0;  // shear: engineering, u_x = shear (y - y_mid)
};

struct Stress {
  double xx = 0, zz = 0, xz = 0;  // tension positive, xz symmetrised
};

// The reference with the clamped layers fixed, strained affinely: positions, periodic
// images, and the tangential springs of the touching pairs.
dem::EngineSnapshot strained(const dem::EngineSnapshot& ref, const std::vector<std::uint8_t>& clamped, double y_mid,
                             const Strain& e) {
  dem::EngineSnapshot s = ref;
  for (std::size_t i = 0; i < s.radius.size(); ++i) {
    s.fixed[i] = clamped[i];
    const double x0 = ref.x[0][i], y0 = ref.y[0][i] - y_mid;
    s.x[0][i] = x0 + e.xx * x0 + e.shear * y0;
    s.y[0][i] = ref.y[0][i] + e.zz * y0;
  }
  s.width = ref.width * (1.0 + e.xx);
  for (dem::ContactRecord& p : s.pairs) {
    const double dx = ref.x[0][p.j] - ref.x[0][p.i] + p.shift, dy = ref.y[0][p.j] - ref.y[0][p.i];
    if (p.touching) {
      const double d = std::sqrt(dx * dx + dy * dy), tx = -dy / d, ty = dx / d;
      p.xi += (e.xx * dx + e.shear * dy) * tx + e.zz * dy * ty;  // the spring follows u_j - u_i
    }
    p.shift *= 1.0 + e.xx;
  }
  return s;
}

}  // namespace

NetworkStiffness network_stiffness(const dem::EngineSnapshot& packing, const dem::EngineParams& model,
                                   const StiffnessOptions& o) {
  const Reference ref = make_reference(packing, model, o.polish_tolerance_over_weight);
  const dem::EngineSnapshot& r = ref.snapshot;
  const std::size_t n = r.radius.size();
  double y_bottom = std::numeric_limits<double>::infinity(), y_top = -y_bottom, d_sum = 0.0;
  std::size_t mobile = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!r.fixed[i]) {
      y_bottom = std::min(y_bottom, r.y[0][i] - r.radius[i]);
      y_top = std::max(y_top, r.y[0][i] + r.radius[i]);
      d_sum += 2.0 * r.radius[i];
      ++mobile;
    }
  if (mobile == 0) throw Error::input("no mobile grain", {.key = "engine/fixed", .expected = "a packing"});
  const double d = d_sum / double(mobile);
  const double free_lo = y_bottom + o.clamp_over_d * d, free_hi = y_top - o.clamp_over_d * d;
  const double band_lo = free_lo + o.margin_over_d * d, band_hi = free_hi - o.margin_over_d * d;
  if (!(band_hi > band_lo))
    throw Error::input("layer too thin for the stiffness measurement",
                       {.key = "layer thickness / mean diameter", .value = std::to_string((y_top - y_bottom) / d),
                        .expected = "more than " + std::to_string(2.0 * (o.clamp_over_d + o.margin_over_d)) +
                                    " mean diameters"});
  NetworkStiffness out;
  std::vector<std::uint8_t> clamped(n);
  for (std::size_t i = 0; i < n; ++i) {
    clamped[i] = r.fixed[i] || r.y[0][i] <= free_lo || r.y[0][i] >= free_hi;
    out.free_grains += !clamped[i];
  }
  const double y_mid = 0.5 * (y_bottom + y_top);
  // The measured contacts: midpoint inside the band, in the reference.
  std::vector<std::uint8_t> measured(r.pairs.size(), 0);
  for (std::size_t k = 0; k < r.pairs.size(); ++k) {
    const dem::ContactRecord& p = r.pairs[k];
    const double mid = 0.5 * (r.y[0][p.i] + r.y[0][p.j]);
    measured[k] = p.touching && mid > band_lo && mid < band_hi;
  }

  const auto stress = [&](const Strain& e) {
    const dem::EngineSnapshot s = strained(r, clamped, y_mid, e);
    const StaticNetwork net(s, model);
    StaticState st = net.state();
    const PolishResult p = net.polish(st, s.external_fx, s.external_fy, o.polish_tolerance_over_weight * ref.mean_weight, 30);
    out.max_iterations = std::max(out.max_iterations, p.iterations);
    out.converged = out.converged && p.converged;
    out.max_at_coulomb = std::max(out.max_at_coulomb, p.at_coulomb);
    out.max_opened = std::max(out.max_opened, p.opened);
    const StaticForces f = net.forces(st, s.external_fx, s.external_fy);
    const double area = s.width * (band_hi - band_lo) * (1.0 + e.zz);
    Stress sigma;
    std::size_t counted = 0;
    for (std::size_t k = 0; k < net.contacts().size(); ++k) {
      const StaticNetwork::Contact& c = net.contacts()[k];
      if (!measured[c.pair_index]) continue;
      ++counted;
      const double lx = st.x[c.j] - st.x[c.i] + c.shift, ly = st.y[c.j] - st.y[c.i];
      const double len = std::sqrt(lx * lx + ly * ly), nx = lx / len, ny = ly / len;
      const double fx = f.f_n[k] * nx - f.f_t[k] * ny, fy = f.f_n[k] * ny + f.f_t[k] * nx;  // on j
      sigma.xx -= fx * lx / area;
      sigma.zz -= fy * ly / area;
      sigma.xz -= 0.5 * (fx * ly + fy * lx) / area;
    }
    out.measured_contacts = counted;
    out.measured_area = area;
    return sigma;
  };
  const double e = o.strain;
  const auto derivative = [&](Strain plus) {
    Strain minus{-plus.xx, -plus.zz, -plus.shear};
    const Stress a = stress(plus), b = stress(minus);
    return Stress{(a.xx - b.xx) / (2 * e), (a.zz - b.zz) / (2 * e), (a.xz - b.xz) / (2 * e)};
  };
  const Stress by_xx = derivative({e, 0, 0}), by_zz = derivative({0, e, 0}), by_shear = derivative({0, 0, e});
  out.c11 = by_xx.xx;
  out.c31 = by_xx.zz;
  out.c13 = by_zz.xx;
  out.c33 = by_zz.zz;
  out.c55 = by_shear.xz;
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

}  // namespace gsr::response
