// Elastic layer on a clamped bottom: see elastic_layer.hpp and docs/elastic-theory.md.
#include "analysis/elastic_layer.hpp"
#include "analysis/fourier_series.hpp"

#include <sleef.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include "core/error.hpp"
#include <string>

namespace gsr::analysis {
namespace {

using fourier::kMaxModes;
using fourier::kPi;
using fourier::kTMax;
using fourier::Mode;
using fourier::periodic_sum;
using fourier::sinc;
using fourier::sl_cos;
using fourier::sl_sin;

// Above this t = q h, exp(-t) is 0 in double precision and the kernels are exactly 0.
constexpr double kTUnderflow = 800.0;

double sl_exp(double a) { return Sleef_expd1_u10purec(a); }
double sl_expm1(double a) { return Sleef_expm1d1_u10purec(a); }

// 16-point Gauss-Legendre rule on [-1, 1] (positive half; nodes symmetric).
constexpr std::array<std::array<double, 2>, 8> kGauss16 = {{
    {0.9894009349916499325961542, 0.02715245941175409485178057},
    {0.9445750230732325760779884, 0.06225352393864789286284384},
    {0.8656312023878317438804679, 0.09515851168249278480992511},
    {0.7554044083550030338951012, 0.1246289712555338720524763},
    {0.6178762444026437484466718, 0.1495959888165767320815017},
    {0.4580167776572273863424194, 0.1691565193950025381893121},
    {0.2816035507792589132304605, 0.1826034150449235888667637},
    {0.09501250983763744018531934, 0.1894506104550684962853967},
}};

void check_layer(const ElasticLayer& layer) {
  if (!(layer.nu > -1.0 && layer.nu <= 0.5))
    throw gsr::Error::input("elastic layer: Poisson ratio nu must be in (-1, 0.5], got " +
                                std::to_string(layer.nu));
  if (!(layer.h > 0.0 && std::isfinite(layer.h)))
    throw gsr::Error::input("elastic layer: thickness h must be positive and finite");
}

void check_load(double theta, double F0) {
  if (!std::isfinite(theta) || !std::isfinite(F0))
    throw gsr::Error::input("elastic layer: load angle and magnitude must be finite");
}

bool is_infinite_period(double period) {
  if (std::isnan(period) || period < 0.0)
    throw gsr::Error::input("elastic layer: period must be >= 0 (0 or inf: infinite layer)");
  return period == 0.0 || std::isinf(period);
}

// Infinite layer:
//   f(x) = (1/pi) int_0^qmax w(q) [c(q) cos(qx) + s(q) sin(qx)] dq,
// qmax = kTMax / decay_length; composite 16-point Gauss-Legendre with panels short
// compared with the kernel's scale in q (1/h: its poles lie at distance O(1/h) from the
// real axis) and with the oscillation period of cos(qx) w(q).
template <std::size_t N, class Modes>
std::vector<std::array<double, N>> fourier_integral(Modes&& modes, std::span<const double> xs,
                                                    double decay_length, double h,
                                                    double window) {
  const double qmax = kTMax / decay_length;
  std::vector<std::array<double, N>> out(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double x = xs[i];
    const double omega = std::fabs(x) + 0.5 * window;
    // Panel width: 1/h (the kernels' nearest complex poles lie ~0.9/h off the real axis,
    // so 16 nodes on a panel of width 1/h are exact to ~1e-19), and at most 4 radians of
    // the oscillation cos(qx) w(q) per panel (error ~ 2^32/32! ~ 1e-26).
    double dq = 1.0 / h;
    if (omega * dq > 4.0) dq = 4.0 / omega;
    const double npanels_real = std::ceil(qmax / dq);
    if (!(npanels_real <= kMaxModes))
      throw gsr::Error::input("elastic layer: |x| / h too large for the Fourier integral");
    const auto npanels = static_cast<std::size_t>(npanels_real);
    dq = qmax / npanels_real;
    std::array<double, N> acc{};
    for (std::size_t p = 0; p < npanels; ++p) {
      const double mid = (static_cast<double>(p) + 0.5) * dq;
      for (const auto& [node, weight] : kGauss16) {
        for (const double sign : {-1.0, 1.0}) {
          const double q = mid + sign * node * 0.5 * dq;
          const Mode<N> m = modes(q);
          const double wq = weight * 0.5 * dq * sinc(0.5 * q * window);
          const double cq = sl_cos(q * x);
          const double sq = sl_sin(q * x);
          for (std::size_t k = 0; k < N; ++k) acc[k] += wq * (m.c[k] * cq + m.s[k] * sq);
        }
      }
    }
    for (std::size_t k = 0; k < N; ++k) out[i][k] = acc[k] / kPi;
  }
  return out;
}

// Real interior amplitudes of the Airy function Phi = q^2 phi-hat (doc section 4):
// Phi(s) = (A + B s) e^{-s} + (C + D (t - s)) e^{-(t - s)}, s = q z, t = q h.
struct AiryCoefficients {
  double A, B, C, D;
};

struct InteriorKernels {  // per unit load density cos(qx): see interior_stress
  AiryCoefficients v, hz;
};

InteriorKernels interior_coefficients(double kappa, double t) {
  if (t > kTUnderflow) return {{1.0, 1.0, 0.0, 0.0}, {0.0, 1.0, 0.0, 0.0}};
  const double E = sl_exp(-t);
  const double E2 = E * E;
  const double Et = E * t;
  const double delta = kappa + E2 * (kappa * kappa + 1.0) + 4.0 * Et * Et + kappa * E2 * E2;
  const double E2tm1 = E * (2.0 * t - 1.0);  // E (2t - 1), bounded
  InteriorKernels k{};
  k.v.A = (2.0 * kappa + E2 * kappa * kappa + E2tm1 * E2tm1) / (2.0 * delta);
  k.v.B = (kappa + E2 - 2.0 * E * Et) / delta;
  k.v.C = (E * (kappa * kappa + 1.0) + 2.0 * Et + 2.0 * E2 * kappa * (E - Et)) / (2.0 * delta);
  k.v.D = (E + 2.0 * Et + E * E2 * kappa) / delta;
  k.hz.A = -(E2 * (kappa * kappa - 1.0) + 4.0 * Et * Et) / (2.0 * delta);
  k.hz.B = (kappa + E2 + 2.0 * E * Et) / delta;
  k.hz.C = (E * (kappa * kappa - 1.0) + 2.0 * Et + 2.0 * E2 * kappa * Et) / (2.0 * delta);
  k.hz.D = (2.0 * Et - E - E * E2 * kappa) / delta;
  return k;
}

struct AiryValues {
  double phi, phi_s, phi_ss;
};

AiryValues airy_values(const AiryCoefficients& a, double s, double u) {
  // e1 = e^{-s}, e2 = e^{-u}, u = t - s >= 0.
  const double e1 = sl_exp(-s);
  const double e2 = sl_exp(-u);
  const double p1 = a.A + a.B * s;
  const double p2 = a.C + a.D * u;
  return {p1 * e1 + p2 * e2, (a.B - p1) * e1 + (p2 - a.D) * e2,
          (p1 - 2.0 * a.B) * e1 + (p2 - 2.0 * a.D) * e2};
}

}  // namespace

double kolosov_kappa(double nu) { return 3.0 - 4.0 * nu; }
double nu_2d_from_nu(double nu) { return nu / (1.0 - nu); }
double nu_from_nu_2d(double nu_2d) { return nu_2d / (1.0 + nu_2d); }

BottomKernels bottom_kernels(double nu, double t) {
  if (!(t >= 0.0)) throw gsr::Error::input("bottom_kernels: t = q h must be >= 0");
  if (t > kTUnderflow) return {0.0, 0.0, 0.0, 0.0};
  const double kappa = kolosov_kappa(nu);
  const double E = sl_exp(-t);
  const double E2 = E * E;
  const double Et = E * t;
  const double m = -sl_expm1(-2.0 * t);  // 1 - E^2 without cancellation at small t
  const double p = 1.0 + E2;
  const double delta = kappa + E2 * (kappa * kappa + 1.0) + 4.0 * Et * Et + kappa * E2 * E2;
  const double f = (kappa + 1.0) / (2.0 * delta);
  BottomKernels k{};
  k.zz_v = f * ((kappa + 1.0) * E * p + 2.0 * Et * m);
  k.xz_v = f * ((1.0 - kappa) * E * m + 2.0 * Et * p);
  k.zz_h = f * ((kappa - 1.0) * E * m + 2.0 * Et * p);
  k.xz_h = f * ((kappa + 1.0) * E * p - 2.0 * Et * m);
  return k;
}

std::vector<BottomStress> bottom_stress(const ElasticLayer& layer, double theta_rad, double F0,
                                        std::span<const double> x, double window,
                                        double period) {
  check_layer(layer);
  check_load(theta_rad, F0);
  if (!(window >= 0.0 && std::isfinite(window)))
    throw gsr::Error::input("bottom_stress: window must be >= 0 and finite");
  for (const double xi : x)
    if (!std::isfinite(xi)) throw gsr::Error::input("bottom_stress: x must be finite");
  const double Fz = F0 * sl_cos(theta_rad);
  const double Fx = F0 * sl_sin(theta_rad);
  const double nu = layer.nu;
  const double h = layer.h;
  auto modes = [nu, h, Fz, Fx](double q) {
    const BottomKernels k = bottom_kernels(nu, q * h);
    Mode<2> m;
    m.c = {Fz * k.zz_v, Fx * k.xz_h};
    m.s = {Fx * k.zz_h, Fz * k.xz_v};
    return m;
  };
  std::vector<std::array<double, 2>> f;
  if (is_infinite_period(period))
    f = fourier_integral<2>(modes, x, h, h, window);
  else
    f = periodic_sum<2>(modes, {Fz, Fx}, x, period, h, window);
  std::vector<BottomStress> out(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) out[i] = {f[i][0], f[i][1]};
  return out;
}

BottomStress bottom_stress(const ElasticLayer& layer, double theta_rad, double F0, double x,
                           double window, double period) {
  const double xs[1] = {x};
  return bottom_stress(layer, theta_rad, F0, std::span<const double>(xs, 1), window, period)[0];
}

InteriorStress interior_stress(const ElasticLayer& layer, double theta_rad, double F0, double x,
                               double z, double period) {
  check_layer(layer);
  check_load(theta_rad, F0);
  if (!(z > 0.0 && z <= layer.h))
    throw gsr::Error::input("interior_stress: depth z must be in (0, h]");
  if (!std::isfinite(x)) throw gsr::Error::input("interior_stress: x must be finite");
  const double Fz = F0 * sl_cos(theta_rad);
  const double Fx = F0 * sl_sin(theta_rad);
  const double kappa = kolosov_kappa(layer.nu);
  const double h = layer.h;
  // Outputs: 0 = sigma_xx, 1 = sigma_zz, 2 = sigma_xz (tension positive). Per unit
  // vertical load density cos(qx): sigma_zz = -Phi cos, sigma_xz = Phi_s sin,
  // sigma_xx = Phi_ss cos; per unit +x load density cos(qx): sigma_zz = -Phi sin,
  // sigma_xz = -Phi_s cos, sigma_xx = Phi_ss sin (doc section 4).
  auto modes = [kappa, h, z, Fz, Fx](double q) {
    const double t = q * h;
    const double s = q * z;
    const double u = q * (h - z);
    const InteriorKernels k = interior_coefficients(kappa, t);
    const AiryValues v = airy_values(k.v, s, u);
    const AiryValues w = airy_values(k.hz, s, u);
    Mode<3> m;
    m.c = {Fz * v.phi_ss, -Fz * v.phi, -Fx * w.phi_s};
    m.s = {Fx * w.phi_ss, -Fx * w.phi, Fz * v.phi_s};
    return m;
  };
  const double xs[1] = {x};
  std::array<double, 3> f{};
  if (is_infinite_period(period)) {
    f = fourier_integral<3>(modes, std::span<const double>(xs, 1), z, h, 0.0)[0];
  } else {
    // Uniform mode of a clamped layer: eps_xx = 0, so sigma_xx = (3-kappa)/(1+kappa) sigma_zz.
    const double r = (3.0 - kappa) / (1.0 + kappa);
    f = periodic_sum<3>(modes, {-r * Fz, -Fz, -Fx}, std::span<const double>(xs, 1), period, z,
                        0.0)[0];
  }
  return {f[0], f[1], f[2]};
}

InteriorStress flamant(double theta_rad, double F0, double x, double z) {
  check_load(theta_rad, F0);
  if (!(z > 0.0) || !std::isfinite(x) || !std::isfinite(z))
    throw gsr::Error::input("flamant: need z > 0 and finite x");
  const double P = F0 * sl_cos(theta_rad);  // downward
  const double Q = F0 * sl_sin(theta_rad);  // towards +x
  const double r2 = x * x + z * z;
  const double c = -2.0 / (kPi * r2 * r2);
  return {c * (P * x * x * z + Q * x * x * x), c * (P * z * z * z + Q * x * z * z),
          c * (P * x * z * z + Q * x * x * z)};
}

}  // namespace gsr::analysis
