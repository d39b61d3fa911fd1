// Shared set-ups for the DEM tests: small packings made deterministically.
#pragma once

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "dem/engine.hpp"

namespace gsr::dem::test {

// Uniform double in [0, 1) from the top 53 bits (std distributions are not portable).
inline double uniform(std::mt19937_64& g) { return double(g() >> 11) * 0x1.0p-53; }

// A bottom line of touching fixed discs (radii in [r_min, 2 r_min]) filling the width W,
// then `mobile` discs on a grid of pitch `pitch` starting at height y0 above the line,
// with random velocities of magnitude up to v_max.
inline Packing grid_packing(std::size_t mobile, double approx_width, double pitch, double y0,
                            double v_max, std::uint64_t seed, double r_min = 0.5) {
  std::mt19937_64 g(seed);
  Packing p;
  double x = 0.0;
  std::vector<double> bottom;
  while (x < approx_width) {
    const double r = r_min * (1.0 + uniform(g));
    bottom.push_back(r);
    x += 2.0 * r;
  }
  p.width = x;
  double cx = 0.0;
  for (double r : bottom) {
    p.add(r, cx + r, 0.0, true);
    cx += 2.0 * r;
  }
  const std::size_t cols = std::size_t(p.width / pitch);
  for (std::size_t k = 0; k < mobile; ++k) {
    const double r = r_min * (1.0 + uniform(g));
    const double px = (double(k % cols) + 0.5) * p.width / double(cols);
    const double py = y0 + pitch * double(k / cols);
    const double vx = v_max * (2.0 * uniform(g) - 1.0), vy = v_max * (2.0 * uniform(g) - 1.0);
    p.add(r, px, py, false, vx, vy);
  }
  return p;
}

// Paper-like parameters for a packing: k_n = 1000 P, k_t = k_n/2, mu = 0.5, per-pair
// critical damping, total normal force clipped, dt = t_c/50 of the smallest pair.
inline EngineParams paper_params(const Packing& p, double g = 1.0, double r_min = 0.5) {
  double mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i]) mass += pi * p.radius[i] * p.radius[i];
  EngineParams e;
  e.gravity = g;
  e.contact.k_n = 1000.0 * mass * g / p.width;
  e.contact.k_t = 0.5 * e.contact.k_n;
  e.contact.mu = 0.5;
  e.contact.zeta = 1.0;
  const double m_eff_min = pi * r_min * r_min / 2.0;
  e.dt = pi * std::sqrt(m_eff_min / e.contact.k_n) / 50.0;
  e.skin = 0.2;
  return e;
}

// Bitwise equality of two double vectors (distinguishes -0.0 and NaN payloads).
inline bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// Bit-for-bit equality of two engine states (derivatives, forces, contact history).
inline bool same_state(const EngineSnapshot& a, const EngineSnapshot& b) {
  for (int k = 0; k < 4; ++k)
    if (!same_bits(a.x[k], b.x[k]) || !same_bits(a.y[k], b.y[k]) ||
        !same_bits(a.theta[k], b.theta[k]))
      return false;
  if (!same_bits(a.fx, b.fx) || !same_bits(a.fy, b.fy) || !same_bits(a.torque, b.torque))
    return false;
  if (a.pairs.size() != b.pairs.size() || a.step != b.step) return false;
  for (std::size_t k = 0; k < a.pairs.size(); ++k) {
    const ContactRecord &p = a.pairs[k], &q = b.pairs[k];
    if (p.i != q.i || p.j != q.j || p.touching != q.touching || p.sliding != q.sliding ||
        !same_bits({p.xi, p.vt_previous, p.shift, p.damping}, {q.xi, q.vt_previous, q.shift, q.damping}))
      return false;
  }
  return a.contacts_made == b.contacts_made && a.contacts_broken == b.contacts_broken;
}


// A continuation check's three engines: packing p after 20000 steps of e, then `straight`
// run n steps further and `first` run n / 2.
struct SplitRun {
  std::size_t n;
  Engine straight, first;
};
inline SplitRun split_run(const Packing& p, const EngineParams& e, std::size_t n = 3000) {
  Engine base(p, e);
  base.run(20000);
  SplitRun r{n, base, base};
  r.straight.run(n);
  r.first.run(n / 2);
  return r;
}

}  // namespace gsr::dem::test
