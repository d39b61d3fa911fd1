// Orthotropic elastic layer on a clamped bottom: see orthotropic_layer.hpp and
// docs/elastic-theory.md, section 11.
//
// Per Fourier mode e^{iqx} the displacements and the tractions on horizontal planes obey
// a first-order system in s = q z, w' = M w with w = (q u_x, q u_z, sigma_xz, sigma_zz)
// up to the phases of the doc; M does not depend on q. A clamped layer is solved from
// the bottom up by its compliance G (u = G tau on a horizontal plane, G = 0 at the
// bottom) and the traction transfer T (tau one step lower = T tau), both 2 x 2: a
// recursion that never meets the growing exponentials a shooting method would.
#include "analysis/orthotropic_layer.hpp"

#include <array>
#include <cmath>
#include <string>

#include "analysis/fourier_series.hpp"
#include "core/error.hpp"

namespace gsr::analysis {
namespace {

using Mat4 = std::array<std::array<double, 4>, 4>;

struct Mat2 {
  double a, b, c, d;  // [[a, b], [c, d]]
};

Mat2 operator*(const Mat2& x, const Mat2& y) {
  return {x.a * y.a + x.b * y.c, x.a * y.b + x.b * y.d, x.c * y.a + x.d * y.c, x.c * y.b + x.d * y.d};
}
Mat2 operator+(const Mat2& x, const Mat2& y) { return {x.a + y.a, x.b + y.b, x.c + y.c, x.d + y.d}; }
Mat2 operator-(const Mat2& x, const Mat2& y) { return {x.a - y.a, x.b - y.b, x.c - y.c, x.d - y.d}; }
Mat2 inverse(const Mat2& x) {
  const double det = x.a * x.d - x.b * x.c;
  return {x.d / det, -x.b / det, -x.c / det, x.a / det};
}

// The constants divided by C33 (only ratios matter).
OrthotropicConstants normalised(const OrthotropicConstants& c) {
  return {c.c11 / c.c33, c.c13 / c.c33, 1.0, c.c55 / c.c33};
}

// The system matrix M for w = (alpha, beta, c, d), constants in any one unit (a single
// layer passes them normalised, C33 = 1, where the divisions by C33 are exact):
//   alpha' = beta + c / C55,  beta' = (d - C13 alpha) / C33,
//   c' = (C11 - C13^2 / C33) alpha + (C13 / C33) d,  d' = -c.
Mat4 system_matrix(const OrthotropicConstants& n) {
  Mat4 m{};
  m[0][1] = 1.0;
  m[0][2] = 1.0 / n.c55;
  m[1][0] = -n.c13 / n.c33;
  m[1][3] = 1.0 / n.c33;
  m[2][0] = n.c11 - n.c13 * n.c13 / n.c33;
  m[2][3] = n.c13 / n.c33;
  m[3][2] = -1.0;
  return m;
}

double row_norm(const Mat4& m) {
  double norm = 0.0;
  for (const auto& row : m) norm = std::max(norm, std::fabs(row[0]) + std::fabs(row[1]) + std::fabs(row[2]) + std::fabs(row[3]));
  return norm;
}

// exp(M delta) by its Taylor series; the caller keeps |M delta| <= 1/2, where 24 terms
// leave a remainder below 2^-24 / 24! ~ 1e-31.
Mat4 propagator(const Mat4& m, double delta) {
  Mat4 sum{}, term{};
  for (int i = 0; i < 4; ++i) sum[i][i] = term[i][i] = 1.0;
  for (int k = 1; k <= 24; ++k) {
    Mat4 next{};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        double acc = 0.0;
        for (int l = 0; l < 4; ++l) acc += term[i][l] * m[l][j];
        next[i][j] = acc * delta / k;
      }
    term = next;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) sum[i][j] += term[i][j];
  }
  return sum;
}

Mat2 block(const Mat4& p, int row, int col) {
  return {p[row][col], p[row][col + 1], p[row + 1][col], p[row + 1][col + 1]};
}

// The kernels of a layer of thickness t from the traction transfer Q (bottom traction =
// Q top traction, tau = (c, d)): a vertical unit load is tau_top = (0, -1), a horizontal
// one tau_top = (-1, 0) (doc section 11 for the phases).
BottomKernels kernels_from_transfer(const Mat2& q) { return {q.d, q.b, -q.c, q.a}; }

}  // namespace

bool is_positive_definite(const OrthotropicConstants& c) {
  return c.c11 > 0.0 && c.c33 > 0.0 && c.c55 > 0.0 && c.c11 * c.c33 > c.c13 * c.c13;
}

void check_positive_definite(const OrthotropicConstants& c) {
  const std::string got = "C11 = " + std::to_string(c.c11) + ", C13 = " + std::to_string(c.c13) +
                          ", C33 = " + std::to_string(c.c33) + ", C55 = " + std::to_string(c.c55);
  if (!(std::isfinite(c.c11) && std::isfinite(c.c13) && std::isfinite(c.c33) && std::isfinite(c.c55)))
    throw gsr::Error::input("orthotropic layer: elastic constants must be finite (" + got + ")");
  if (!is_positive_definite(c))
    throw gsr::Error::input("orthotropic layer: elastic constants not positive definite (" + got +
                            "; expected C11 > 0, C33 > 0, C55 > 0 and C11 C33 > C13^2)");
}

OrthotropicConstants isotropic_constants(double nu) {
  if (!(nu > -1.0 && nu < 0.5))
    throw gsr::Error::input("isotropic_constants: nu must be in (-1, 0.5), got " + std::to_string(nu));
  const double lambda = 2.0 * nu / (1.0 - 2.0 * nu);  // lambda / mu in plane strain
  return {lambda + 2.0, lambda, lambda + 2.0, 1.0};
}

double slowest_decay_rate(const OrthotropicConstants& c) {
  check_positive_definite(c);
  // The exponents -p of a mode solve C55 p^4 - b p^2 + C11 C55 = 0 (C33 = 1), with
  // b = C11 - C13^2 - 2 C13 C55; the decay rate is the smallest Re p > 0.
  const OrthotropicConstants n = normalised(c);
  const double b = n.c11 - n.c13 * n.c13 - 2.0 * n.c13 * n.c55;
  const double disc = b * b - 4.0 * n.c55 * n.c55 * n.c11;
  if (disc >= 0.0) {  // two real roots p^2 > 0 (their product is C11 > 0, their sum b / C55 > 0)
    const double smaller = (b - std::sqrt(disc)) / (2.0 * n.c55);
    return std::sqrt(smaller);
  }
  // p^2 = x +- i y: Re sqrt(x + i y) = sqrt((|p^2| + x) / 2)
  const double x = b / (2.0 * n.c55), y = std::sqrt(-disc) / (2.0 * n.c55);
  return std::sqrt(0.5 * (std::sqrt(x * x + y * y) + x));
}

std::vector<BottomKernels> orthotropic_kernels(const OrthotropicConstants& c, double t1, std::size_t count) {
  check_positive_definite(c);
  if (!(t1 > 0.0 && std::isfinite(t1))) throw gsr::Error::input("orthotropic_kernels: t1 = q1 h must be > 0 and finite");
  const Mat4 m = system_matrix(normalised(c));
  // Steps of one size for every mode: t1 / per_mode with |M step| <= 1/2.
  const double per_mode_real = std::ceil(2.0 * row_norm(m) * t1);
  if (!(per_mode_real * static_cast<double>(count) <= fourier::kMaxModes))
    throw gsr::Error::input("orthotropic_kernels: too many steps (layer too thick for its constants)");
  const auto per_mode = static_cast<std::size_t>(per_mode_real);
  const Mat4 p = propagator(m, t1 / per_mode_real);
  const Mat2 p11 = block(p, 0, 0), p12 = block(p, 0, 2), p21 = block(p, 2, 0), p22 = block(p, 2, 2);
  Mat2 g{0.0, 0.0, 0.0, 0.0};  // compliance at the bottom: clamped
  Mat2 q{1.0, 0.0, 0.0, 1.0};  // traction transfer of a layer of no thickness
  std::vector<BottomKernels> out;
  out.reserve(count);
  for (std::size_t n = 1; n <= count; ++n) {
    for (std::size_t k = 0; k < per_mode; ++k) {
      g = inverse(p11 - g * p21) * (g * p22 - p12);  // one step higher
      q = q * (p21 * g + p22);                     // the new top step's transfer comes first
    }
    out.push_back(kernels_from_transfer(q));
  }
  return out;
}

namespace {

void check_load(double theta_rad, double F0, std::span<const double> x, double window, double period) {
  if (!(period > 0.0 && std::isfinite(period)))
    throw gsr::Error::input("orthotropic layer: the period must be positive and finite (the layer is periodic)");
  if (!std::isfinite(theta_rad) || !std::isfinite(F0))
    throw gsr::Error::input("orthotropic layer: load angle and magnitude must be finite");
  if (!(window >= 0.0 && std::isfinite(window)))
    throw gsr::Error::input("bottom_stress: window must be >= 0 and finite");
  for (const double xi : x)
    if (!std::isfinite(xi)) throw gsr::Error::input("bottom_stress: x must be finite");
}

// The windowed bottom stress from the kernels of the modes n = 1 .. nmax (kernels[n - 1]).
std::vector<BottomStress> stress_from_kernels(const std::vector<BottomKernels>& kernels, double theta_rad,
                                              double F0, std::span<const double> x, double window, double period,
                                              double decay_length) {
  const double Fz = F0 * fourier::sl_cos(theta_rad);
  const double Fx = F0 * fourier::sl_sin(theta_rad);
  auto modes = [&](double q) {
    const auto n = static_cast<std::size_t>(std::nearbyint(q * period / (2.0 * fourier::kPi)));
    const BottomKernels& k = kernels[n - 1];
    fourier::Mode<2> mode;
    mode.c = {Fz * k.zz_v, Fx * k.xz_h};
    mode.s = {Fx * k.zz_h, Fz * k.xz_v};
    return mode;
  };
  const auto f = fourier::periodic_sum<2>(modes, {Fz, Fx}, x, period, decay_length, window);
  std::vector<BottomStress> out(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) out[i] = {f[i][0], f[i][1]};
  return out;
}

}  // namespace

std::vector<BottomStress> bottom_stress(const OrthotropicLayer& layer, double theta_rad, double F0,
                                        std::span<const double> x, double window, double period) {
  check_positive_definite(layer.c);
  if (!(layer.h > 0.0 && std::isfinite(layer.h)))
    throw gsr::Error::input("orthotropic layer: thickness h must be positive and finite");
  check_load(theta_rad, F0, x, window, period);
  // A mode falls off like exp(-p q h): the series runs up to p q h = kTMax.
  const double decay = layer.h * slowest_decay_rate(layer.c);
  const std::size_t nmax = fourier::mode_count(period, decay);
  const std::vector<BottomKernels> kernels = orthotropic_kernels(layer.c, 2.0 * fourier::kPi * layer.h / period, nmax);
  return stress_from_kernels(kernels, theta_rad, F0, x, window, period, decay);
}

void check_stack(const LayerStack& stack) {
  if (stack.empty()) throw gsr::Error::input("layer stack: no layer");
  for (std::size_t k = 0; k < stack.size(); ++k) {
    if (!(stack[k].h > 0.0 && std::isfinite(stack[k].h)))
      throw gsr::Error::input("layer stack: layer " + std::to_string(k + 1) + " (from the bottom) has thickness " +
                              std::to_string(stack[k].h) + ", expected positive and finite");
    check_positive_definite(stack[k].c);
  }
}

double decay_length(const LayerStack& stack) {
  check_stack(stack);
  double length = 0.0;
  for (const OrthotropicLayer& layer : stack) length += layer.h * slowest_decay_rate(layer.c);
  return length;
}

std::vector<BottomKernels> stack_kernels(const LayerStack& stack, double period, std::size_t count) {
  check_stack(stack);
  if (!(period > 0.0 && std::isfinite(period))) throw gsr::Error::input("stack_kernels: the period must be positive and finite");
  // One unit for every layer: the bottom layer's C33.
  const double unit = stack.front().c.c33;
  std::vector<Mat4> m;
  for (const OrthotropicLayer& layer : stack)
    m.push_back(system_matrix({layer.c.c11 / unit, layer.c.c13 / unit, layer.c.c33 / unit, layer.c.c55 / unit}));
  std::vector<BottomKernels> out;
  out.reserve(count);
  double steps_taken = 0.0;
  for (std::size_t n = 1; n <= count; ++n) {
    const double q = 2.0 * fourier::kPi * static_cast<double>(n) / period;
    Mat2 g{0.0, 0.0, 0.0, 0.0};  // compliance at the bottom: clamped
    Mat2 t{1.0, 0.0, 0.0, 1.0};  // traction transfer of no thickness
    for (std::size_t k = 0; k < stack.size(); ++k) {  // welded interfaces: u and tau carry over
      const double s = q * stack[k].h;
      const double steps = std::ceil(2.0 * row_norm(m[k]) * s);  // |M step| <= 1/2
      steps_taken += steps;
      if (!(steps_taken <= 1e8)) throw gsr::Error::input("stack_kernels: too many steps (stack too thick for its period)");
      const Mat4 p = propagator(m[k], s / steps);
      const Mat2 p11 = block(p, 0, 0), p12 = block(p, 0, 2), p21 = block(p, 2, 0), p22 = block(p, 2, 2);
      for (std::size_t i = 0; i < static_cast<std::size_t>(steps); ++i) {
        g = inverse(p11 - g * p21) * (g * p22 - p12);
        t = t * (p21 * g + p22);
      }
    }
    out.push_back(kernels_from_transfer(t));
  }
  return out;
}

std::vector<BottomStress> bottom_stress(const LayerStack& stack, double theta_rad, double F0,
                                        std::span<const double> x, double window, double period) {
  check_load(theta_rad, F0, x, window, period);
  const double decay = decay_length(stack);
  const std::vector<BottomKernels> kernels = stack_kernels(stack, period, fourier::mode_count(period, decay));
  return stress_from_kernels(kernels, theta_rad, F0, x, window, period, decay);
}

}  // namespace gsr::analysis
