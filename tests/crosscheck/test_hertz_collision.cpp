// The Hertz normal law (contact.normal_law: hertz, dem::HertzSpring) on the two-disc
// collision. Head on and undamped it has a closed form: with f = K delta^(3/2),
// K = k_n / sqrt(R_0 + R_1), energy gives the largest overlap
//   delta_max = (5 m_eff u0^2 / (4 K))^(2/5)
// and the contact lasts t_H = 2 I delta_max / u0, I = int_0^1 (1 - x^(5/2))^(-1/2) dx
// = (2/5) B(2/5, 1/2); the collision is symmetric in time (delta_max at t_H / 2) and
// elastic. CVODE (root finding at the contact's end) and the engine's Gear scheme are held
// to it; the oblique collision with friction then checks that the engine converges to
// CVODE with the Hertz law as it does with the linear one.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "crosscheck/two_disc_cvode.hpp"
#include "crosscheck/two_disc_engine.hpp"

using namespace gsr;
using namespace gsr::crosscheck;

namespace {

constexpr double kWidth = 16.0;

std::uint8_t hertz_index() {
  const auto k = dem::normal_law_index("hertz");
  REQUIRE(k.has_value());
  return *k;
}

// Radii 0.5 and 0.625, touching at t = 0 on the x axis, approaching at u0 = 1.
TwoDiscSetup hertz_pair(double zeta, double k_t, double mu) {
  TwoDiscSetup s;
  s.contact.k_n = 1e4;
  s.contact.k_t = k_t;
  s.contact.mu = mu;
  s.contact.zeta = zeta;
  s.contact.normal_law = hertz_index();
  s.radius = {0.5, 0.625};
  return s;
}

struct HertzClosedForm {
  double delta_max, duration;
};

HertzClosedForm closed_form(const TwoDiscSetup& s, double u0) {
  const double K = s.contact.k_n / std::sqrt(s.radius[0] + s.radius[1]);
  const double m = TwoDiscModel(s).reduced_mass();
  const double delta_max = std::pow(5.0 * m * u0 * u0 / (4.0 * K), 0.4);
  const double I = 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  return {delta_max, 2.0 * I * delta_max / u0};
}

std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3e", v);
  return b;
}

double relative_normal_velocity(const TrajectorySample& s) {
  return s.disc[1].vx - s.disc[0].vx;  // the line of centres stays the x axis
}

}  // namespace

TEST_CASE("Hertz head-on, undamped: CVODE and the engine against the closed form") {
  TwoDiscSetup s = hertz_pair(0.0, 0.0, 0.0);
  s.disc[0] = {2.0, 1.0, 0.0, 0.6, 0.1, 0.0};
  s.disc[1] = {3.125, 1.0, 0.0, -0.4, 0.1, 0.0};
  const HertzClosedForm ex = closed_form(s, 1.0);
  const double t_h = ex.duration;
  // Samples every t_H / 20 up to 1.5 t_H (the middle one at t_H / 2).
  std::vector<double> times;
  for (int k = 0; k <= 30; ++k) times.push_back(k * t_h / 20.0);
  const TrajectorySample* mid = nullptr;

  const CvodeTrajectory cv = integrate_cvode(s, times);
  mid = &cv.samples[10];
  REQUIRE(!cv.changes.empty());
  const double end_cv = cv.changes.back().t;
  CHECK(cv.changes.back().to == Regime::apart);
  // BDF at rtol 1e-10: errors of 1e-8 relative.
  CHECK(std::fabs(end_cv - t_h) < 1e-7 * t_h);
  CHECK(std::fabs(mid->delta - ex.delta_max) < 1e-7 * ex.delta_max);
  CHECK(std::fabs(relative_normal_velocity(*mid)) < 1e-7);
  CHECK(std::fabs(relative_normal_velocity(cv.samples.back()) - 1.0) < 1e-7);  // elastic
  MESSAGE("Hertz head-on: closed form delta_max " << ex.delta_max << ", t_H " << t_h << "; CVODE ends the contact at "
          << end_cv / t_h << " t_H, delta(t_H/2) / delta_max - 1 = " << sci(mid->delta / ex.delta_max - 1.0)
          << ", exit speed - 1 = " << sci(relative_normal_velocity(cv.samples.back()) - 1.0));

  // The engine at dt = t_H / 200 and / 400. Its time step comes from k_n: t_c / dt of the
  // linear law would be 200 t_c / t_H (here about 60).
  double err[2];
  for (int r = 0; r < 2; ++r) {
    const int n = r == 0 ? 200 : 400;
    const EngineTrajectory en = run_engine(s, times, t_h / n, kWidth);
    const double d_mid = std::fabs(en.samples[10].delta / ex.delta_max - 1.0);
    const double d_exit = std::fabs(relative_normal_velocity(en.samples.back()) - 1.0);
    err[r] = std::max(d_mid, d_exit);
    // Gear's error is O(dt^3) on smooth motion; delta^(3/2) has an unbounded second
    // derivative at the touch, a point of lower order (below). 1e-4 is (1/200)^(3/2) / 3.5.
    CHECK(d_mid < 1e-4);
    CHECK(d_exit < 1e-4);
    MESSAGE("Hertz head-on, Gear4 dt = t_H/" << n << ": delta(t_H/2) / delta_max - 1 = "
            << sci(en.samples[10].delta / ex.delta_max - 1.0) << ", exit speed - 1 = "
            << sci(relative_normal_velocity(en.samples.back()) - 1.0));
  }
  // The order of that point: delta ~ t near the touch, so the force's error per step is
  // O(dt^(5/2)) there; measured 2.5.
  const double order = std::log2(err[0] / err[1]);
  MESSAGE("Hertz head-on, Gear4: observed order t_H/200 -> t_H/400: " << order);
  CHECK(order > 2.2);
  CHECK(order < 3.2);
}

TEST_CASE("Hertz oblique with spin and friction: the engine converges to CVODE") {
  // A gap of 1e-3 closes at t = 1e-3: the Hertz force and dashpot both vanish at the touch,
  // so the contact is entered by CVODE's event at delta = 0 rather than at t = 0.
  TwoDiscSetup s = hertz_pair(0.3, 0.5e4, 0.5);
  s.disc[0] = {2.0, 1.0, 0.0, 0.5, 0.3, 3.0};
  s.disc[1] = {3.126, 1.0, 0.0, -0.5, -0.2, -1.0};
  const double t_h = closed_form(s, 1.0).duration;
  std::vector<double> times;
  for (int k = 0; k <= 20; ++k) times.push_back(k * t_h / 10.0);
  const CvodeTrajectory cv = integrate_cvode(s, times);
  REQUIRE(cv.changes.size() >= 2);
  CHECK(cv.samples.back().regime == Regime::apart);
  double dv[3];
  const int steps[3] = {100, 200, 400};
  for (int r = 0; r < 3; ++r) {
    const EngineTrajectory en = run_engine(s, times, t_h / steps[r], kWidth);
    const TrajectorySample &e = en.samples.back(), &c = cv.samples.back();
    dv[r] = 0.0;
    for (int i = 0; i < 2; ++i)
      dv[r] = std::max({dv[r], std::fabs(e.disc[i].vx - c.disc[i].vx), std::fabs(e.disc[i].vy - c.disc[i].vy),
                        std::fabs(e.disc[i].omega - c.disc[i].omega) * s.radius[i]});
    MESSAGE("Hertz oblique, Gear4 dt = t_H/" << steps[r] << " - CVODE after the collision: max |dv| " << sci(dv[r]));
  }
  // The rectangle-rule spring makes the engine first order in dt, as with the linear law.
  for (int r = 0; r < 2; ++r) {
    const double order = std::log2(dv[r] / dv[r + 1]);
    MESSAGE("observed order t_H/" << steps[r] << " -> t_H/" << steps[r + 1] << ": " << order);
    CHECK(order > 0.8);
    CHECK(order < 1.3);
  }
  CHECK(dv[2] < 1e-2);
}
