// Physics checks of the elastic-layer theory (docs/elastic-theory.md, section 8), plus one
// regression test of exact bits (the last test case) that makes the NO_FMA_TOO run meaningful.
#include "analysis/elastic_layer.hpp"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include "core/error.hpp"
#include <vector>

using namespace gsr::analysis;

namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;
constexpr double kDeg = kPi / 180.0;

// 16-point Gauss-Legendre on [-1, 1] (positive half), for integrals over x in the tests.
constexpr std::array<std::array<double, 2>, 8> kGL = {{
    {0.9894009349916499325961542, 0.02715245941175409485178057},
    {0.9445750230732325760779884, 0.06225352393864789286284384},
    {0.8656312023878317438804679, 0.09515851168249278480992511},
    {0.7554044083550030338951012, 0.1246289712555338720524763},
    {0.6178762444026437484466718, 0.1495959888165767320815017},
    {0.4580167776572273863424194, 0.1691565193950025381893121},
    {0.2816035507792589132304605, 0.1826034150449235888667637},
    {0.09501250983763744018531934, 0.1894506104550684962853967},
}};

// Gauss-Legendre nodes and weights on [a, b] split into `panels` panels.
void gl_nodes(double a, double b, int panels, std::vector<double>& x, std::vector<double>& w) {
  x.clear();
  w.clear();
  const double d = (b - a) / panels;
  for (int p = 0; p < panels; ++p) {
    const double mid = a + (p + 0.5) * d;
    for (const auto& [node, weight] : kGL) {
      for (const double sign : {-1.0, 1.0}) {
        x.push_back(mid + sign * node * 0.5 * d);
        w.push_back(weight * 0.5 * d);
      }
    }
  }
}

struct Moments {
  double zz0, xz0, zz1, xz1, zz2;  // integrals of sigma, x sigma, x^2 sigma_zz
};

Moments integrate(const ElasticLayer& layer, double theta, double F0, double window,
                  double period, double a, double b, int panels) {
  std::vector<double> x, w;
  gl_nodes(a, b, panels, x, w);
  const std::vector<BottomStress> s = bottom_stress(layer, theta, F0, x, window, period);
  Moments m{0, 0, 0, 0, 0};
  for (std::size_t i = 0; i < x.size(); ++i) {
    m.zz0 += w[i] * s[i].sigma_zz;
    m.xz0 += w[i] * s[i].sigma_xz;
    m.zz1 += w[i] * x[i] * s[i].sigma_zz;
    m.xz1 += w[i] * x[i] * s[i].sigma_xz;
    m.zz2 += w[i] * x[i] * x[i] * s[i].sigma_zz;
  }
  return m;
}

std::uint64_t bits(double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

}  // namespace

TEST_CASE("bottom kernels agree with an independent displacement (Navier) solution") {
  // Reference values: plane-strain Navier equations solved as a 4x4 first-order system
  // with a 40-digit matrix exponential (mpmath), tractions imposed at the top and
  // u = 0 at the bottom; no Airy function, no compatibility argument. Columns:
  // nu, t = q h, zz_v, xz_v, zz_h, xz_h.
  const double ref[][6] = {
      {0.1, 0.3, 0.99446472711578634269, 0.035275799142093929436, 0.28086322887173244428,
       0.90236944096717189963},
      {0.33, 0.3, 0.9794435295139071209, 0.13788963841945384549, 0.27381603411782391267,
       0.85950847448593353221},
      {0.49, 0.3, 0.96243320913243820947, 0.25566567940759731374, 0.26579284235831550317,
       0.81052576487166536803},
      {0.1, 1.7, 0.70943448156059831515, 0.19914765249953423475, 0.51233854179426144517,
       0.043903841809302992996},
      {0.33, 1.7, 0.67531676753377605405, 0.31849799923572179609, 0.46509376871367953697,
       -0.057662079856012650352},
      {0.49, 1.7, 0.67174645606680354361, 0.43268860717701560049, 0.44231788969478649262,
       -0.14674255794372228774},
      {0.1, 4.0, 0.14572074199456252832, 0.080448342971178093223, 0.12063879715742851024,
       -0.055231528936689556763},
      {0.33, 4.0, 0.15391258368339869903, 0.10555024803899945849, 0.12514630297505211867,
       -0.076629239093691420687},
      {0.49, 4.0, 0.17655346287816068252, 0.14005196854811743478, 0.14145857723103062782,
       -0.10476827370447792656},
  };
  for (const auto& r : ref) {
    CAPTURE(r[0]);
    CAPTURE(r[1]);
    const BottomKernels k = bottom_kernels(r[0], r[1]);
    CHECK(k.zz_v == doctest::Approx(r[2]).epsilon(1e-13));
    CHECK(k.xz_v == doctest::Approx(r[3]).epsilon(1e-13));
    CHECK(k.zz_h == doctest::Approx(r[4]).epsilon(1e-13));
    CHECK(k.xz_h == doctest::Approx(r[5]).epsilon(1e-13));
  }
}

TEST_CASE("kernels at small q h: total force and torque and the rough-bottom lateral moment") {
  for (const double nu : {0.0, 0.2, 0.28, 0.4, 0.5}) {
    CAPTURE(nu);
    for (const double t : {1e-3, 1e-6}) {
      const BottomKernels k = bottom_kernels(nu, t);
      // q -> 0: the bottom carries the whole force (continuity with the n = 0 term).
      CHECK(k.zz_v == doctest::Approx(1.0).epsilon(10 * t));
      CHECK(k.xz_h == doctest::Approx(1.0).epsilon(10 * t));
      // first order in q: torque balance (zz_h ~ t) and int x sigma_xz = nu/(1-nu) h F_z.
      CHECK(k.zz_h / t == doctest::Approx(1.0).epsilon(10 * t));
      CHECK(k.xz_v / t == doctest::Approx(nu / (1.0 - nu)).epsilon(10 * t).scale(1.0));
    }
    const BottomKernels k0 = bottom_kernels(nu, 0.0);
    CHECK(k0.zz_v == doctest::Approx(1.0).epsilon(1e-15));
    CHECK(k0.xz_h == doctest::Approx(1.0).epsilon(1e-15));
    CHECK(k0.zz_h == 0.0);
    CHECK(k0.xz_v == 0.0);
  }
}

TEST_CASE("force and torque balance: moments of the bottom stress") {
  // Zeroth moments: integral of sigma_zz = F0 cos(theta), of sigma_xz = F0 sin(theta).
  // First moments (infinite layer): torque about the load point,
  //   int x sigma_zz dx = h F_x (exact, any nu);
  // rough bottom: int eps_xx dx = 0 at every depth gives
  //   int x sigma_xz dx = nu/(1-nu) h F_z = nu_2d h F_z.
  // Second moment (from the t^2 term of the kernel, doc section 5):
  //   int x^2 sigma_zz dx = (nu/(1-nu) h^2 + window^2/12) F_z.
  // Infinite layer: the profile decays like exp(-a |x| / h), a = 1.0 (nu = 0.2) to 0.83
  // (nu = 0.4); |x| < 30 h leaves < 1e-9 even in the second moment.
  // Periodic layer: integral over one period (first moments are not defined there).
  // 1e-6 relative; absolute 1e-6 F0 (1e-6 h F0) when the component vanishes.
  const double h = 1.3;
  const double F0 = 2.5;
  for (const double theta_deg : {0.0, 45.0, 30.0}) {
    for (const double nu : {0.2, 0.28, 0.4}) {
      for (const double window : {0.0, 0.4 * h}) {
        CAPTURE(theta_deg);
        CAPTURE(nu);
        CAPTURE(window);
        const ElasticLayer layer{nu, h};
        const double th = theta_deg * kDeg;
        const double Fz = F0 * std::cos(th);
        const double Fx = F0 * std::sin(th);
        const Moments inf = integrate(layer, th, F0, window, 0.0, -30 * h, 30 * h, 40);
        CHECK(inf.zz0 == doctest::Approx(Fz).epsilon(1e-6).scale(F0));
        CHECK(inf.xz0 == doctest::Approx(Fx).epsilon(1e-6).scale(F0));
        CHECK(inf.zz1 == doctest::Approx(h * Fx).epsilon(1e-6).scale(h * F0));
        CHECK(inf.xz1 == doctest::Approx(nu / (1 - nu) * h * Fz).epsilon(1e-6).scale(h * F0));
        CHECK(inf.zz2 == doctest::Approx((nu / (1 - nu) * h * h + window * window / 12) * Fz)
                             .epsilon(1e-6)
                             .scale(h * h * F0));
        const double W = 4.3 * h;
        const Moments per = integrate(layer, th, F0, window, W, -0.5 * W, 0.5 * W, 8);
        CHECK(per.zz0 == doctest::Approx(Fz).epsilon(1e-6).scale(F0));
        CHECK(per.xz0 == doctest::Approx(Fx).epsilon(1e-6).scale(F0));
      }
    }
  }
}

TEST_CASE("vertical load: sigma_zz even and sigma_xz odd in x") {
  const ElasticLayer layer{0.28, 1.0};
  for (const double period : {0.0, 4.3}) {
    for (const double window : {0.0, 0.4}) {
      for (const double x : {0.1, 0.37, 1.0, 1.9}) {
        CAPTURE(period);
        CAPTURE(x);
        const BottomStress p = bottom_stress(layer, 0.0, 1.0, x, window, period);
        const BottomStress m = bottom_stress(layer, 0.0, 1.0, -x, window, period);
        CHECK(p.sigma_zz == doctest::Approx(m.sigma_zz).epsilon(1e-14).scale(1.0));
        CHECK(p.sigma_xz == doctest::Approx(-m.sigma_xz).epsilon(1e-14).scale(1.0));
        CHECK(std::fabs(p.sigma_xz) > 1e-4);  // not trivially zero
      }
      CHECK(std::fabs(bottom_stress(layer, 0.0, 1.0, 0.0, window, period).sigma_xz) < 1e-15);
    }
  }
  // and an inclined load is not symmetric
  const BottomStress p = bottom_stress(layer, 45 * kDeg, 1.0, 0.5, 0.0, 0.0);
  const BottomStress m = bottom_stress(layer, 45 * kDeg, 1.0, -0.5, 0.0, 0.0);
  CHECK(std::fabs(p.sigma_zz - m.sigma_zz) > 0.1);
}

TEST_CASE("near the load the interior stress is Flamant's plus a regular correction") {
  // Exact statement (doc section 7): sigma_layer(x, z) = sigma_Flamant(x, z) + (F0/h) R(x/h, z/h)
  // with R smooth and bounded near the load point. So D(z) = (h/F0)(sigma - sigma_F) at
  // x = xi z is bounded while (h/F0) sigma_F ~ 2h/(pi z) diverges, and D converges
  // linearly as z -> 0: D(z) = R(0,0) + O(z).
  const double h = 1.0;
  const double F0 = 1.0;
  for (const double nu : {0.2, 0.4}) {
    const ElasticLayer layer{nu, h};
    for (const double theta_deg : {0.0, 45.0}) {
      for (const double xi : {0.0, 0.5}) {
        CAPTURE(nu);
        CAPTURE(theta_deg);
        CAPTURE(xi);
        const double th = theta_deg * kDeg;
        std::array<std::array<double, 3>, 3> D{};
        const double zs[3] = {h / 10, h / 20, h / 40};
        for (int i = 0; i < 3; ++i) {
          const double z = zs[i];
          const InteriorStress s = interior_stress(layer, th, F0, xi * z, z, 0.0);
          const InteriorStress f = flamant(th, F0, xi * z, z);
          D[i] = {h / F0 * (s.sigma_xx - f.sigma_xx), h / F0 * (s.sigma_zz - f.sigma_zz),
                  h / F0 * (s.sigma_xz - f.sigma_xz)};
          if (theta_deg == 0.0 && xi == 0.0) CHECK(h / F0 * f.sigma_zz < -5.0);  // singular part
        }
        for (int c = 0; c < 3; ++c) {
          CAPTURE(c);
          for (int i = 0; i < 3; ++i) CHECK(std::fabs(D[i][c]) < 2.0);
          const double d1 = std::fabs(D[1][c] - D[0][c]);
          const double d2 = std::fabs(D[2][c] - D[1][c]);
          CHECK(d2 <= 0.7 * d1 + 1e-9);
          CHECK(d2 < 0.05);
        }
      }
    }
  }
}

TEST_CASE("interior stress at z = h is minus the bottom stress and periodic agrees with infinite") {
  const ElasticLayer layer{0.3, 1.0};
  for (const double theta_deg : {0.0, 45.0}) {
    for (const double x : {0.0, 0.3, -1.1}) {
      for (const double period : {0.0, 4.3}) {
        CAPTURE(period);
        const double th = theta_deg * kDeg;
        const InteriorStress s = interior_stress(layer, th, 1.0, x, 1.0, period);
        const BottomStress b = bottom_stress(layer, th, 1.0, x, 0.0, period);
        CHECK(-s.sigma_zz == doctest::Approx(b.sigma_zz).epsilon(1e-12).scale(1.0));
        CHECK(-s.sigma_xz == doctest::Approx(b.sigma_xz).epsilon(1e-12).scale(1.0));
      }
      // uniform (n = 0) interior term, incl. sigma_xx = nu/(1-nu) sigma_zz of a clamped layer,
      // checked against the Fourier integral through the large-period limit:
      const InteriorStress a = interior_stress(layer, 0.2, 1.0, x, 0.5, 0.0);
      const InteriorStress p = interior_stress(layer, 0.2, 1.0, x, 0.5, 60.0);
      CHECK(a.sigma_xx == doctest::Approx(p.sigma_xx).epsilon(1e-9).scale(1.0));
      CHECK(a.sigma_zz == doctest::Approx(p.sigma_zz).epsilon(1e-9).scale(1.0));
      CHECK(a.sigma_xz == doctest::Approx(p.sigma_xz).epsilon(1e-9).scale(1.0));
    }
  }
}

TEST_CASE("no overflow at large q h or tiny windows or nu near 1/2") {
  const double F0 = 1.0;
  // thick layer compared with the period: only the uniform mode survives
  {
    const ElasticLayer layer{0.3, 50.0};
    const BottomStress s = bottom_stress(layer, 30 * kDeg, F0, 0.2, 0.0, 1.0);
    CHECK(std::isfinite(s.sigma_zz));
    CHECK(std::isfinite(s.sigma_xz));
    CHECK(s.sigma_zz == doctest::Approx(std::cos(30 * kDeg)).epsilon(1e-12));
    CHECK(s.sigma_xz == doctest::Approx(std::sin(30 * kDeg)).epsilon(1e-12));
  }
  // kernels far beyond the underflow of exp(-q h)
  for (const double t : {700.0, 746.0, 1e5, 1e300, std::numeric_limits<double>::infinity()}) {
    const BottomKernels k = bottom_kernels(0.3, t);
    CHECK(std::isfinite(k.zz_v));
    CHECK(std::isfinite(k.xz_v));
    CHECK(std::isfinite(k.zz_h));
    CHECK(std::isfinite(k.xz_h));
    CHECK(std::fabs(k.zz_v) < 1e-290);
  }
  // tiny window == no window
  {
    const ElasticLayer layer{0.28, 1.0};
    for (const double period : {0.0, 4.3}) {
      const BottomStress a = bottom_stress(layer, 45 * kDeg, F0, 0.3, 1e-12, period);
      const BottomStress b = bottom_stress(layer, 45 * kDeg, F0, 0.3, 0.0, period);
      CHECK(a.sigma_zz == doctest::Approx(b.sigma_zz).epsilon(1e-12));
      CHECK(a.sigma_xz == doctest::Approx(b.sigma_xz).epsilon(1e-12));
    }
  }
  // thin layer (many modes) stays finite and integrates to the force
  {
    const ElasticLayer layer{0.28, 0.01};
    const Moments m = integrate(layer, 0.0, F0, 0.0, 1.0, -0.5, 0.5, 200);
    CHECK(m.zz0 == doctest::Approx(1.0).epsilon(1e-6));
  }
  // incompressible limit
  for (const double nu : {0.4999999, 0.5}) {
    const ElasticLayer layer{nu, 1.0};
    const BottomStress s = bottom_stress(layer, 45 * kDeg, F0, 0.4, 0.4, 4.3);
    CHECK(std::isfinite(s.sigma_zz));
    CHECK(std::isfinite(s.sigma_xz));
  }
  const BottomStress a = bottom_stress({0.4999999, 1.0}, 45 * kDeg, F0, 0.4, 0.4, 4.3);
  const BottomStress b = bottom_stress({0.5, 1.0}, 45 * kDeg, F0, 0.4, 0.4, 4.3);
  CHECK(a.sigma_zz == doctest::Approx(b.sigma_zz).epsilon(1e-6));
  CHECK(a.sigma_xz == doctest::Approx(b.sigma_xz).epsilon(1e-6));
}

TEST_CASE("periodic layer = infinite layer plus its periodic images") {
  // Poisson summation: the Fourier series with period W equals sum_k f_inf(x + k W),
  // which converges since f_inf decays like exp(-a |x|/h), a = 0.83 to 1 for nu = 0.4 to 0.2.
  const double h = 1.0;
  for (const double nu : {0.2, 0.4}) {
    for (const double theta_deg : {0.0, 45.0}) {
      for (const double window : {0.0, 0.4}) {
        const ElasticLayer layer{nu, h};
        const double th = theta_deg * kDeg;
        const double W = 4.3 * h;
        for (const double x : {0.0, 0.8, 2.1}) {
          CAPTURE(nu);
          CAPTURE(theta_deg);
          CAPTURE(x);
          double zz = 0.0, xz = 0.0;
          for (int k = -8; k <= 8; ++k) {
            const BottomStress s = bottom_stress(layer, th, 1.0, x + k * W, window, 0.0);
            zz += s.sigma_zz;
            xz += s.sigma_xz;
          }
          const BottomStress p = bottom_stress(layer, th, 1.0, x, window, W);
          CHECK(p.sigma_zz == doctest::Approx(zz).epsilon(1e-10).scale(1.0));
          CHECK(p.sigma_xz == doctest::Approx(xz).epsilon(1e-10).scale(1.0));
        }
        // large period: images negligible for |x| << W
        for (const double x : {0.0, 0.5, -1.5}) {
          const BottomStress a = bottom_stress(layer, th, 1.0, x, window, 0.0);
          const BottomStress p = bottom_stress(layer, th, 1.0, x, window, 40.0 * h);
          CHECK(p.sigma_zz == doctest::Approx(a.sigma_zz).epsilon(1e-10).scale(1.0));
          CHECK(p.sigma_xz == doctest::Approx(a.sigma_xz).epsilon(1e-10).scale(1.0));
        }
      }
    }
  }
  // and with the paper's W = 4.3 h the images matter (about 1e-3 near |x| = W/2)
  const ElasticLayer layer{0.28, 1.0};
  const double d = bottom_stress(layer, 0.0, 1.0, 2.1, 0.0, 4.3).sigma_zz -
                   bottom_stress(layer, 0.0, 1.0, 2.1, 0.0, 0.0).sigma_zz;
  CHECK(std::fabs(d) > 1e-4);
}

TEST_CASE("window average: the profile is the running mean of the point profile") {
  // (1/l) int_{x-l/2}^{x+l/2} f(xi) dxi computed from point values vs the sinc-weighted series.
  const ElasticLayer layer{0.28, 1.0};
  const double l = 0.4;
  for (const double period : {0.0, 4.3}) {
    for (const double x : {0.0, 0.6}) {
      std::vector<double> xs, ws;
      gl_nodes(x - l / 2, x + l / 2, 2, xs, ws);
      const auto s = bottom_stress(layer, 45 * kDeg, 1.0, xs, 0.0, period);
      double zz = 0, xz = 0;
      for (std::size_t i = 0; i < xs.size(); ++i) {
        zz += ws[i] * s[i].sigma_zz / l;
        xz += ws[i] * s[i].sigma_xz / l;
      }
      const BottomStress w = bottom_stress(layer, 45 * kDeg, 1.0, x, l, period);
      CHECK(w.sigma_zz == doctest::Approx(zz).epsilon(1e-11).scale(1.0));
      CHECK(w.sigma_xz == doctest::Approx(xz).epsilon(1e-11).scale(1.0));
    }
  }
}

TEST_CASE("Flamant solution: force balance at every depth") {
  // x = z tan(phi) maps the real line onto (-pi/2, pi/2) with a smooth integrand.
  for (const double theta_deg : {0.0, 30.0}) {
    const double th = theta_deg * kDeg;
    const double z = 0.8;
    std::vector<double> phis, ws;
    gl_nodes(-kPi / 2, kPi / 2, 8, phis, ws);
    double zz = 0, xz = 0, zz1 = 0;
    for (std::size_t i = 0; i < phis.size(); ++i) {
      const double c = std::cos(phis[i]);
      const double x = z * std::tan(phis[i]);
      const double jac = z / (c * c);
      const InteriorStress f = flamant(th, 1.0, x, z);
      zz += ws[i] * jac * f.sigma_zz;
      xz += ws[i] * jac * f.sigma_xz;
      zz1 += ws[i] * jac * x * f.sigma_zz;
    }
    CHECK(-zz == doctest::Approx(std::cos(th)).epsilon(1e-12).scale(1.0));
    CHECK(-xz == doctest::Approx(std::sin(th)).epsilon(1e-12).scale(1.0));
    // torque about the load point at depth z: int x (-sigma_zz) dx = z F_x
    CHECK(-zz1 == doctest::Approx(z * std::sin(th)).epsilon(1e-12).scale(1.0));
  }
}

TEST_CASE("vector and scalar evaluation give the same bits and invalid input throws") {
  const ElasticLayer layer{0.28, 1.0};
  const std::vector<double> xs = {-1.0, 0.0, 0.25, 2.0};
  for (const double period : {0.0, 4.3}) {
    const auto v = bottom_stress(layer, 45 * kDeg, 1.0, xs, 0.4, period);
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const BottomStress s = bottom_stress(layer, 45 * kDeg, 1.0, xs[i], 0.4, period);
      CHECK(bits(s.sigma_zz) == bits(v[i].sigma_zz));
      CHECK(bits(s.sigma_xz) == bits(v[i].sigma_xz));
    }
  }
  CHECK_THROWS_AS(bottom_stress({0.6, 1.0}, 0.0, 1.0, 0.0, 0.0, 0.0), gsr::Error);
  CHECK_THROWS_AS(bottom_stress({-1.0, 1.0}, 0.0, 1.0, 0.0, 0.0, 0.0), gsr::Error);
  CHECK_THROWS_AS(bottom_stress({0.3, 0.0}, 0.0, 1.0, 0.0, 0.0, 0.0), gsr::Error);
  CHECK_THROWS_AS(bottom_stress(layer, 0.0, 1.0, 0.0, -0.1, 0.0), gsr::Error);
  CHECK_THROWS_AS(bottom_stress(layer, 0.0, 1.0, 0.0, 0.0, -4.0), gsr::Error);
  CHECK_THROWS_AS(bottom_stress(layer, 0.0, 1.0, std::nan(""), 0.0, 4.0), gsr::Error);
  CHECK_THROWS_AS(interior_stress(layer, 0.0, 1.0, 0.0, 1.5, 0.0), gsr::Error);
  CHECK(nu_2d_from_nu(nu_from_nu_2d(0.38)) == doctest::Approx(0.38));
  CHECK(nu_from_nu_2d(1.0 / 3.0) == doctest::Approx(0.25));
  CHECK(kolosov_kappa(0.25) == 2.0);
}

TEST_CASE("regression: exact bits of a few values (not a physics check)") {
  // Recorded from this implementation (x86-64, g++ 12, -O2 -ffp-contract=off, SLEEF 3.5.1).
  // They pin the bits so that the NO_FMA_TOO run (GLIBC_TUNABLES without AVX2/FMA) proves
  // that no CPU-dependent libm path is taken. The physics is checked by the tests above;
  // if the algorithm changes on purpose, re-record these (print with %a).
  const ElasticLayer rl{0.28, 1.0};
  const ElasticLayer gg{0.25, 1.0};
  const BottomStress a = bottom_stress(rl, 0.0, 1.0, 0.0, 0.4, 4.3);
  const BottomStress b = bottom_stress(gg, 45 * kDeg, 1.0, 0.7, 0.4, 4.3);
  const BottomStress c = bottom_stress(rl, 45 * kDeg, 1.0, -0.9, 0.4, 0.0);
  const BottomKernels k = bottom_kernels(0.28, 1.4611973196127583);
  CHECK(a.sigma_zz == 0x1.91f74fd4aee96p-1);
  CHECK(b.sigma_zz == 0x1.ab8a187dc91eap-2);
  CHECK(b.sigma_xz == 0x1.4f2ca55bd6ccp-2);
  CHECK(c.sigma_zz == -0x1.0ee098b9a18a3p-4);
  CHECK(c.sigma_xz == 0x1.495f5b974119cp-4);
  CHECK(k.xz_v == 0x1.28dc3ab119d83p-2);
}
