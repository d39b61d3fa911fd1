// The horizontally periodic Fourier synthesis shared by the elastic-layer theories
// (elastic_layer.cpp, orthotropic_layer.cpp): a bottom profile of a layer of period W is
// f0 / W plus a cosine and sine series whose amplitudes each theory's kernels give.
// Internal to lib/analysis. Transcendentals are SLEEF's scalar u10 purec functions.
#pragma once

#include <sleef.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "core/error.hpp"

namespace gsr::analysis::fourier {

inline constexpr double kPi = 3.141592653589793238462643383279502884;

// Kernels are summed up to q * L_decay = kTMax, where L_decay is the length over which a
// mode decays (h for the isotropic bottom, z inside): beyond it every mode is below
// exp(-50) * 100 ~ 2e-20 of the load.
inline constexpr double kTMax = 50.0;
inline constexpr double kMaxModes = 1e8;

inline double sl_sin(double a) { return Sleef_sind1_u10purec(a); }
inline double sl_cos(double a) { return Sleef_cosd1_u10purec(a); }

// sin(y)/y, the Fourier factor of the window average over a length l, y = q l / 2.
inline double sinc(double y) {
  if (std::fabs(y) < 1e-4) return 1.0 - y * y / 6.0;  // next term y^4/120 < 1e-18
  return sl_sin(y) / y;
}

// One Fourier mode of N output fields: field_k(x) += c[k] cos(qx) + s[k] sin(qx),
// for a unit-amplitude cos(qx) component of the load (load components already included).
template <std::size_t N>
struct Mode {
  std::array<double, N> c{};
  std::array<double, N> s{};
};

// The number of modes of a periodic series whose modes fall off like exp(-q decay_length).
inline std::size_t mode_count(double period, double decay_length) {
  const double nmax_real = std::ceil(kTMax * period / (2.0 * kPi * decay_length));
  if (!(nmax_real <= kMaxModes))
    throw gsr::Error::input("elastic layer: period / thickness too large (too many modes)");
  return static_cast<std::size_t>(nmax_real);
}

// The windowed amplitudes w(q_n) (c_n, s_n) of the modes n = 1 .. nmax (index 0 unused);
// modes(q) gives (c, s), w is the window factor.
template <std::size_t N, class Modes>
std::vector<Mode<N>> windowed_modes(Modes&& modes, double period, std::size_t nmax, double window) {
  std::vector<Mode<N>> table(nmax + 1);
  for (std::size_t n = 1; n <= nmax; ++n) {
    const double q = 2.0 * kPi * static_cast<double>(n) / period;
    Mode<N> m = modes(q);
    const double w = sinc(0.5 * q * window);
    for (std::size_t k = 0; k < N; ++k) {
      table[n].c[k] = w * m.c[k];
      table[n].s[k] = w * m.s[k];
    }
  }
  return table;
}

// cos(q_n x) and sin(q_n x) of the phase 2 pi n x / W reduced to [-1/2, 1/2] periods (exact).
inline void mode_phase(double x_over_period, std::size_t n, double& ca, double& sa) {
  double r = static_cast<double>(n) * x_over_period;
  r -= std::nearbyint(r);
  const double a = 2.0 * kPi * r;
  ca = sl_cos(a);
  sa = sl_sin(a);
}

// Periodic synthesis:
//   f(x) = f0 / W + (2/W) sum_{n=1}^{nmax} w(q_n) [c_n cos(q_n x) + s_n sin(q_n x)],
// q_n = 2 pi n / W; modes(q) gives (c, s); w is the window factor.
template <std::size_t N, class Modes>
std::vector<std::array<double, N>> periodic_sum(Modes&& modes, const std::array<double, N>& f0,
                                                std::span<const double> xs, double period,
                                                double decay_length, double window) {
  const std::size_t nmax = mode_count(period, decay_length);
  const std::vector<Mode<N>> table = windowed_modes<N>(modes, period, nmax, window);
  std::vector<std::array<double, N>> out(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double xi = xs[i] / period;
    std::array<double, N> acc{};
    for (std::size_t n = 1; n <= nmax; ++n) {
      double ca, sa;
      mode_phase(xi, n, ca, sa);
      for (std::size_t k = 0; k < N; ++k) acc[k] += table[n].c[k] * ca + table[n].s[k] * sa;
    }
    for (std::size_t k = 0; k < N; ++k) out[i][k] = f0[k] / period + 2.0 * acc[k] / period;
  }
  return out;
}

// The same synthesis on one fixed grid for many mode tables (a fit): the cos and sin of
// every mode at every x are computed once. Gives periodic_sum's numbers, bit for bit.
class PeriodicGrid {
 public:
  PeriodicGrid(std::span<const double> xs, double period) : xs_(xs.begin(), xs.end()), period_(period) {}

  template <std::size_t N>
  std::vector<std::array<double, N>> synthesize(const std::vector<Mode<N>>& table, const std::array<double, N>& f0) {
    const std::size_t nmax = table.size() - 1, nx = xs_.size();
    extend(nmax);
    std::vector<std::array<double, N>> out(nx);
    for (std::size_t i = 0; i < nx; ++i) {
      std::array<double, N> acc{};
      for (std::size_t n = 1; n <= nmax; ++n) {
        const double ca = cos_[(n - 1) * nx + i], sa = sin_[(n - 1) * nx + i];
        for (std::size_t k = 0; k < N; ++k) acc[k] += table[n].c[k] * ca + table[n].s[k] * sa;
      }
      for (std::size_t k = 0; k < N; ++k) out[i][k] = f0[k] / period_ + 2.0 * acc[k] / period_;
    }
    return out;
  }

  // A bottom profile: the two fields (sigma_zz, sigma_xz) of a load (Fz, Fx), unpacked.
  void synthesize_profile(const std::vector<Mode<2>>& table, double Fz, double Fx, std::vector<double>& zz,
                          std::vector<double>& xz) {
    const auto f = synthesize<2>(table, {Fz, Fx});
    zz.resize(f.size());
    xz.resize(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) {
      zz[i] = f[i][0];
      xz[i] = f[i][1];
    }
  }

 private:
  void extend(std::size_t modes) {
    const std::size_t nx = xs_.size();
    if (modes <= modes_) return;
    cos_.resize(modes * nx);
    sin_.resize(modes * nx);
    for (std::size_t n = modes_ + 1; n <= modes; ++n)
      for (std::size_t i = 0; i < nx; ++i) mode_phase(xs_[i] / period_, n, cos_[(n - 1) * nx + i], sin_[(n - 1) * nx + i]);
    modes_ = modes;
  }
  std::vector<double> xs_;
  double period_;
  std::vector<double> cos_, sin_;  // [mode n - 1][x]
  std::size_t modes_ = 0;
};

}  // namespace gsr::analysis::fourier
