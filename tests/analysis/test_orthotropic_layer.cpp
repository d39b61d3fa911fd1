// Checks of the orthotropic layer theory (docs/elastic-theory.md, section 11): the
// isotropic limit, force and torque balance, the clamped-bottom moment, parity, the decay
// rate, and refused input. An independent finite-element solution of a strongly
// anisotropic layer is test_orthotropic_fe.cpp.
#include "analysis/orthotropic_layer.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "analysis/elastic_layer.hpp"
#include "core/error.hpp"

using namespace gsr::analysis;

namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;
constexpr double kDeg = kPi / 180.0;

// A strongly anisotropic medium: stiff horizontally, soft in shear.
constexpr OrthotropicConstants kAniso{4.0, 0.6, 1.0, 0.25};

struct Moments {
  double zz0 = 0, xz0 = 0, zz1 = 0, xz1 = 0;
};

// Integrals over one period [-W/2, W/2] by the midpoint rule on the (smooth, periodic)
// point profile: exponentially accurate for a periodic analytic function.
Moments moments(const OrthotropicLayer& layer, double theta, double period, int points) {
  std::vector<double> x;
  for (int k = 0; k < points; ++k) x.push_back(-0.5 * period + (k + 0.5) * period / points);
  const auto s = bottom_stress(layer, theta, 1.0, x, 0.0, period);
  Moments m;
  const double dx = period / points;
  for (std::size_t k = 0; k < x.size(); ++k) {
    m.zz0 += s[k].sigma_zz * dx;
    m.xz0 += s[k].sigma_xz * dx;
    m.zz1 += x[k] * s[k].sigma_zz * dx;
    m.xz1 += x[k] * s[k].sigma_xz * dx;
  }
  return m;
}

}  // namespace

TEST_CASE("Orthotropic kernels with isotropic constants are the isotropic kernels") {
  for (const double nu : {0.0, 0.2, 0.28, 0.4, 0.49}) {
    const OrthotropicConstants c = isotropic_constants(nu);
    CHECK(slowest_decay_rate(c) == doctest::Approx(1.0).epsilon(1e-7));
    const double t1 = 0.37;
    const auto k = orthotropic_kernels(c, t1, 60);
    for (std::size_t n = 1; n <= k.size(); n += 7) {
      const BottomKernels e = bottom_kernels(nu, t1 * n);
      INFO("nu = " << nu << ", t = " << t1 * n);
      CHECK(std::fabs(k[n - 1].zz_v - e.zz_v) < 1e-12);
      CHECK(std::fabs(k[n - 1].xz_v - e.xz_v) < 1e-12);
      CHECK(std::fabs(k[n - 1].zz_h - e.zz_h) < 1e-12);
      CHECK(std::fabs(k[n - 1].xz_h - e.xz_h) < 1e-12);
    }
  }
}

TEST_CASE("Orthotropic profiles with isotropic constants are the isotropic profiles (1e-8)") {
  const double h = 1.0, W = 4.3, window = 0.4;
  std::vector<double> x;
  for (int k = -60; k <= 60; ++k) x.push_back(0.05 * k);
  for (const double nu : {0.1, 0.28, 0.45})
    for (const double theta : {0.0, 30.0, 45.0, -75.0}) {
      const auto a = bottom_stress(OrthotropicLayer{isotropic_constants(nu), h}, theta * kDeg, 1.0, x, window, W);
      const auto b = bottom_stress(ElasticLayer{nu, h}, theta * kDeg, 1.0, x, window, W);
      for (std::size_t k = 0; k < x.size(); ++k) {
        INFO("nu = " << nu << ", theta = " << theta << ", x = " << x[k]);
        CHECK(std::fabs(a[k].sigma_zz - b[k].sigma_zz) < 1e-8);
        CHECK(std::fabs(a[k].sigma_xz - b[k].sigma_xz) < 1e-8);
      }
    }
}

TEST_CASE("Orthotropic layer: force balance, torque balance and the clamped-bottom moment") {
  // Over one period: int S_zz = F cos(theta), int S_xz = F sin(theta); int x S_zz = h F_x
  // (torque about the load point); int x S_xz = (C13 / C33) h F_z (the clamp forbids net
  // stretching: sigma_xx = (C13 / C33) sigma_zz on average over x at every depth). The
  // first moments need a period long against the decay length, where the images of the
  // load no longer reach the cell's edges.
  for (const OrthotropicConstants c : {kAniso, OrthotropicConstants{1.0, 0.3, 2.5, 0.8}}) {
    const double h = 1.0;
    const double p = slowest_decay_rate(c);
    const double W = 60.0 / p;  // exp(-p W / 2) ~ 1e-13 at the cell edge
    for (const double theta : {0.0, 45.0, 90.0}) {
      const double Fz = std::cos(theta * kDeg), Fx = std::sin(theta * kDeg);
      const Moments m = moments(OrthotropicLayer{c, h}, theta * kDeg, W, 6000);
      INFO("C11 = " << c.c11 << ", theta = " << theta);
      CHECK(m.zz0 == doctest::Approx(Fz).epsilon(1e-9).scale(1.0));
      CHECK(m.xz0 == doctest::Approx(Fx).epsilon(1e-9).scale(1.0));
      CHECK(std::fabs(m.zz1 - h * Fx) < 1e-6);
      CHECK(std::fabs(m.xz1 - c.c13 / c.c33 * h * Fz) < 1e-6);
    }
  }
}

TEST_CASE("Orthotropic layer: a vertical load gives an even sigma_zz and an odd sigma_xz") {
  std::vector<double> x, minus;
  for (int k = 1; k <= 30; ++k) {
    x.push_back(0.1 * k);
    minus.push_back(-0.1 * k);
  }
  const OrthotropicLayer layer{kAniso, 1.0};
  const auto a = bottom_stress(layer, 0.0, 1.0, x, 0.4, 4.3);
  const auto b = bottom_stress(layer, 0.0, 1.0, minus, 0.4, 4.3);
  for (std::size_t k = 0; k < x.size(); ++k) {
    CHECK(std::fabs(a[k].sigma_zz - b[k].sigma_zz) < 1e-13);
    CHECK(std::fabs(a[k].sigma_xz + b[k].sigma_xz) < 1e-13);
  }
  // And theta -> -theta mirrors the profile: S_zz(x) -> S_zz(-x), S_xz(x) -> -S_xz(-x).
  const auto c = bottom_stress(layer, 30.0 * kDeg, 1.0, x, 0.4, 4.3);
  const auto d = bottom_stress(layer, -30.0 * kDeg, 1.0, minus, 0.4, 4.3);
  for (std::size_t k = 0; k < x.size(); ++k) {
    CHECK(std::fabs(c[k].sigma_zz - d[k].sigma_zz) < 1e-13);
    CHECK(std::fabs(c[k].sigma_xz + d[k].sigma_xz) < 1e-13);
  }
}

TEST_CASE("Orthotropic decay rate: the slowest mode of the layer") {
  // Deep in a thick layer the kernels fall off like exp(-p t) times a slowly varying
  // factor (an oscillating one where the exponents are complex): the envelope, the
  // largest |kernel| over t in [50, 100] and in [150, 200], falls by exp(-100 p).
  for (const OrthotropicConstants c : {kAniso, OrthotropicConstants{1.0, 0.3, 2.5, 0.8}, OrthotropicConstants{2.0, 1.2, 1.0, 0.1}}) {
    const double p = slowest_decay_rate(c);
    const auto k = orthotropic_kernels(c, 0.25, 800);  // t up to 200
    const auto envelope = [&](std::size_t from, std::size_t to) {
      double m = 0.0;
      for (std::size_t n = from; n <= to; ++n) m = std::max(m, std::fabs(k[n - 1].zz_v));
      return m;
    };
    const double rate = std::log(envelope(200, 400) / envelope(600, 800)) / 100.0;
    INFO("C11 = " << c.c11 << ", C55 = " << c.c55 << ", p = " << p);
    CHECK(rate == doctest::Approx(p).epsilon(0.02));
  }
}

TEST_CASE("Orthotropic layer: refused input") {
  const std::vector<double> x{0.0};
  for (const OrthotropicConstants bad : {OrthotropicConstants{1.0, 1.0, 1.0, 1.0}, OrthotropicConstants{1.0, 0.0, -1.0, 1.0},
                                         OrthotropicConstants{1.0, 0.0, 1.0, 0.0}, OrthotropicConstants{-1.0, 0.0, 1.0, 1.0},
                                         OrthotropicConstants{1.0, 2.0, 1.0, 1.0}, OrthotropicConstants{NAN, 0.0, 1.0, 1.0}})
    CHECK_THROWS_AS(bottom_stress(OrthotropicLayer{bad, 1.0}, 0.0, 1.0, x, 0.0, 4.0), gsr::Error);
  CHECK_THROWS_AS(bottom_stress(OrthotropicLayer{kAniso, 1.0}, 0.0, 1.0, x, 0.0, 0.0), gsr::Error);
  CHECK_THROWS_AS(bottom_stress(OrthotropicLayer{kAniso, -1.0}, 0.0, 1.0, x, 0.0, 4.0), gsr::Error);
  CHECK_THROWS_AS(bottom_stress(OrthotropicLayer{kAniso, 1.0}, 0.0, 1.0, x, -0.1, 4.0), gsr::Error);
}
