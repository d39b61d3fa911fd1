// The engine's Gear scheme against two references on the two-disc collision: the closed
// form of the head-on collision and SUNDIALS CVODE (BDF, tight tolerances, root finding at
// every discontinuity of the contact law) for an oblique collision with spin and friction.
// The measured differences and the integrators' work are printed (MESSAGE).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "crosscheck/head_on_exact.hpp"
#include "crosscheck/spring_bias.hpp"
#include "crosscheck/two_disc_cvode.hpp"
#include "crosscheck/two_disc_engine.hpp"
#include "dem/timestep.hpp"

using namespace gsr;
using namespace gsr::crosscheck;

namespace {

constexpr double kWidth = 16.0;  // periodic width: the discs move < 0.1 during a run

// Paper-like law (k_t = k_n / 2, mu = 0.5), radii 0.5 and 0.625 (m_eff = 0.48), touching
// at t = 0 on the x axis and approaching at relative normal speed u0 = 1. Starting at the
// touch puts the one jump of the law (the dashpot force -c v_n at delta = 0) at t = 0 for
// every scheme, so that the comparison measures the schemes and not where a fixed step
// happens to fall on the jump.
TwoDiscSetup base(double zeta) {
  TwoDiscSetup s;
  s.contact.k_n = 1e4;
  s.contact.k_t = 0.5e4;
  s.contact.mu = 0.5;
  s.contact.zeta = zeta;
  s.radius = {0.5, 0.625};
  return s;
}

// Relative velocity along the line of centres only (a common drift along y is allowed).
TwoDiscSetup head_on(double zeta) {
  TwoDiscSetup s = base(zeta);
  s.disc[0] = {2.0, 1.0, 0.0, 0.6, 0.1, 0.0};
  s.disc[1] = {3.125, 1.0, 0.0, -0.4, 0.1, 0.0};
  return s;
}

// Tangential velocity of the contact points -1.375 u0 (centres -0.5, spins -0.875): the
// contact sticks first, then slides.
TwoDiscSetup oblique(double zeta) {
  TwoDiscSetup s = base(zeta);
  s.disc[0] = {2.0, 1.0, 0.0, 0.5, 0.3, 3.0};
  s.disc[1] = {3.125, 1.0, 0.0, -0.5, -0.2, -1.0};
  return s;
}

double contact_time(const TwoDiscSetup& s) {
  return dem::undamped_contact_time(s.contact.k_n, TwoDiscModel(s).reduced_mass());
}

// Every t_c / 10 up to 2 t_c: multiples of t_c/50, t_c/100 and t_c/200; the discs have
// separated by 1.3 t_c at the latest.
std::vector<double> sample_times(double t_c) {
  std::vector<double> t;
  for (int k = 0; k <= 20; ++k) t.push_back(k * t_c / 10.0);
  return t;
}

std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3e", v);
  return b;
}

// Largest absolute differences of velocities, angular velocities, positions and angles.
struct Diff {
  double v = 0.0, w = 0.0, x = 0.0, theta = 0.0;
};

Diff difference(const TrajectorySample& a, const TrajectorySample& b) {
  Diff d;
  for (std::size_t i = 0; i < 2; ++i) {
    const DiscState &p = a.disc[i], &q = b.disc[i];
    d.v = std::max({d.v, std::fabs(p.vx - q.vx), std::fabs(p.vy - q.vy)});
    d.w = std::max(d.w, std::fabs(p.omega - q.omega));
    d.x = std::max({d.x, std::fabs(p.x - q.x), std::fabs(p.y - q.y)});
    d.theta = std::max(d.theta, std::fabs(p.theta - q.theta));
  }
  return d;
}

Diff max_difference(const std::vector<TrajectorySample>& a, const std::vector<TrajectorySample>& b,
                    double t_max = 1e300) {
  Diff m;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].t >= t_max) continue;
    const Diff d = difference(a[k], b[k]);
    m = {std::max(m.v, d.v), std::max(m.w, d.w), std::max(m.x, d.x), std::max(m.theta, d.theta)};
  }
  return m;
}

std::vector<TrajectorySample> exact_samples(const HeadOnExact& ex, const std::vector<double>& times) {
  std::vector<TrajectorySample> out;
  for (double t : times) {
    TrajectorySample s;
    s.t = t;
    s.disc = ex.state(t);
    out.push_back(s);
  }
  return out;
}

// The predicted spring bias at t_end as a sample-shaped difference (engine - reference).
TrajectorySample shifted(const TrajectorySample& ref, const SpringBias& b) {
  TrajectorySample s = ref;
  for (std::size_t i = 0; i < 2; ++i) {
    s.disc[i].vx += b.dvx[i];
    s.disc[i].vy += b.dvy[i];
    s.disc[i].omega += b.domega[i];
    s.disc[i].x += b.dx[i];
    s.disc[i].y += b.dy[i];
    s.disc[i].theta += b.dtheta[i];
  }
  return s;
}

std::string counts(const CvodeCounts& c) {
  return std::to_string(c.total_rhs()) + " RHS evaluations (" + std::to_string(c.rhs) +
         " integrator + " + std::to_string(c.rhs_jacobian) + " DQ Jacobian, " +
         std::to_string(c.jacobians) + " Jacobians), " + std::to_string(c.steps) + " steps, " +
         std::to_string(c.restarts) + " restarts, " + std::to_string(c.root_evals) +
         " event evaluations";
}

}  // namespace

TEST_CASE("head-on: CVODE (rtol 1e-10) against the closed-form damped oscillator") {
  for (double zeta : {0.3, 1.0}) {
    CAPTURE(zeta);
    const TwoDiscSetup s = head_on(zeta);
    const double t_c = contact_time(s);
    const std::vector<double> times = sample_times(t_c);
    const HeadOnExact ex(s);
    const CvodeTrajectory cv = integrate_cvode(s, times);
    const Diff d = max_difference(cv.samples, exact_samples(ex, times));
    // Global error of a BDF run is typically 10-100 x rtol: 1e-8 u0 and 1e-8 u0 t_c.
    CHECK(d.v < 1e-8);
    CHECK(d.x < 1e-8 * t_c);
    REQUIRE(cv.changes.size() == 2);
    CHECK(cv.changes[0].from == Regime::stick);
    CHECK(cv.changes[0].to == Regime::clipped);
    CHECK(cv.changes[1].to == Regime::apart);
    // Root location: CVODE's time tolerance is ~100 ulp of t.
    CHECK(std::fabs(cv.changes[0].t - ex.clip_time()) < 1e-8 * t_c);
    CHECK(std::fabs(cv.changes[1].t - ex.separation_time()) < 1e-8 * t_c);
    MESSAGE("head-on zeta " << zeta << ": CVODE - exact: max |dv| " << sci(d.v) << " u0, max |dx| "
            << sci(d.x / t_c) << " u0 t_c; clip at " << cv.changes[0].t / t_c << " t_c (exact "
            << ex.clip_time() / t_c << "), separation at " << cv.changes[1].t / t_c
            << " t_c; " << counts(cv.counts));
  }
}

TEST_CASE("head-on: engine Gear4 at dt = t_c/50 against the closed form") {
  for (double zeta : {0.3, 1.0}) {
    CAPTURE(zeta);
    const TwoDiscSetup s = head_on(zeta);
    const double t_c = contact_time(s), omega = std::sqrt(s.contact.k_n / TwoDiscModel(s).reduced_mass());
    const std::vector<double> times = sample_times(t_c);
    const HeadOnExact ex(s);
    const std::vector<TrajectorySample> exact = exact_samples(ex, times);
    Diff smooth[2];
    for (int r = 0; r < 2; ++r) {
      const int n = r == 0 ? 50 : 100;
      const double dt = t_c / n, wh = omega * dt;
      const EngineTrajectory en = run_engine(s, times, dt, kWidth);
      const Diff all = max_difference(en.samples, exact);
      smooth[r] = max_difference(en.samples, exact, ex.clip_time());
      if (n != 50) continue;
      // Tolerance from dt: on the smooth stretch a third-order error, (w dt)^3 u0 with a
      // unit constant; at the clipping kink the jerk jumps by w^2 |delta'(t_clip)| and a
      // step that straddles it misses up to (w dt)^2 |delta'(t_clip)| / 8 of velocity
      // (the kink error of the trapezoid rule); no other non-smooth point acts (the
      // dashpot jump is at t = 0, the contact ends with zero force on both sides).
      const double tol_v = wh * wh * wh + wh * wh * std::fabs(ex.overlap_rate(ex.clip_time())) / 8.0;
      CHECK(all.v < tol_v);
      CHECK(all.x < tol_v * times.back());
      MESSAGE("head-on zeta " << zeta << ": Gear4 dt = t_c/50 - exact: max |dv| " << sci(all.v)
              << " u0 (tolerance " << sci(tol_v) << "), max |dx| " << sci(all.x / t_c)
              << " u0 t_c, final |dv| " << sci(difference(en.samples.back(), exact.back()).v)
              << "; " << en.force_evaluations << " force evaluations");
    }
    // Before the kink the scheme is third order.
    const double order = std::log2(smooth[0].v / smooth[1].v);
    CHECK(order > 2.7);
    CHECK(order < 3.3);
    MESSAGE("head-on zeta " << zeta << ": Gear4 error before clipping " << sci(smooth[0].v)
            << " (t_c/50), " << sci(smooth[1].v) << " (t_c/100): order " << order);
  }
}

TEST_CASE("oblique with spin and friction: engine Gear4 converges to CVODE at first order") {
  for (double zeta : {0.3, 1.0}) {
    CAPTURE(zeta);
    const TwoDiscSetup s = oblique(zeta);
    const double t_c = contact_time(s);
    const std::vector<double> times = sample_times(t_c);
    const CvodeTrajectory cv = integrate_cvode(s, times);  // rtol 1e-10, atol 1e-12

    // The reference first: its error must be far below the differences measured below.
    CvodeSettings tight;
    tight.rtol = 1e-12;
    tight.atol = 1e-14;
    const CvodeTrajectory cv12 = integrate_cvode(s, times, tight);
    const Diff self = max_difference(cv.samples, cv12.samples);
    CHECK(self.v < 1e-8);
    CHECK(self.w < 1e-7);
    std::string seq;
    for (const RegimeChange& c : cv.changes)
      seq += std::string(" ") + regime_name(c.to) + "@" + std::to_string(c.t / t_c).substr(0, 6);
    MESSAGE("oblique zeta " << zeta << ": CVODE regimes: stick@0" << seq << " (t_c); rtol 1e-10 vs 1e-12: |dv| "
            << sci(self.v) << ", |dw| " << sci(self.w) << "; " << counts(cv.counts)
            << "; at rtol 1e-12: " << cv12.counts.total_rhs() << " RHS evaluations");
    const TrajectorySample& end = cv.samples.back();
    MESSAGE("oblique zeta " << zeta << ": CVODE state at 2 t_c: v0 = (" << end.disc[0].vx << ", "
            << end.disc[0].vy << "), v1 = (" << end.disc[1].vx << ", " << end.disc[1].vy
            << "), omega = (" << end.disc[0].omega << ", " << end.disc[1].omega << ") (before: v0 = (0.5, 0.3), "
            << "v1 = (-0.5, -0.2), omega = (3, -1))");
    // Sticking, then sliding, then the clipped unloading and separation.
    REQUIRE(cv.changes.size() >= 3);
    CHECK(cv.changes.front().from == Regime::stick);
    CHECK(cv.changes.front().to == Regime::slip);
    CHECK(cv.changes.back().to == Regime::apart);
    CHECK(cv.samples.back().regime == Regime::apart);

    const int steps[3] = {50, 100, 200};
    Diff final_d[3], residual[3];
    for (int r = 0; r < 3; ++r) {
      const double dt = t_c / steps[r];
      const EngineTrajectory en = run_engine(s, times, dt, kWidth);
      const TrajectorySample &e = en.samples.back(), &c = cv.samples.back();
      final_d[r] = difference(e, c);
      const Diff traj = max_difference(en.samples, cv.samples);
      // Tolerance from dt: the leading term is the engine's rectangle-rule spring, a bias
      // (dt/2)(v_t(t) - v_t(t_a)) on the spring over each stick phase (spring_bias.hpp),
      // exactly proportional to dt. The rest (Gear's own error, the kinks of the law,
      // the stick/slip switches found to within a step) is O(dt^2): measured at most a
      // sixth of the leading term at t_c/50 (zeta = 1), a quarter is allowed.
      const SpringBias bias = spring_bias(s, dt, times.back());
      const TrajectorySample predicted = shifted(c, bias);
      const Diff p = difference(predicted, c);
      residual[r] = difference(e, predicted);
      CHECK(residual[r].v <= 0.25 * p.v);
      CHECK(residual[r].w <= 0.25 * p.w);
      CHECK(residual[r].x <= 0.25 * p.x);
      CHECK(residual[r].theta <= 0.25 * p.theta);
      CHECK(final_d[r].v <= 1.25 * p.v);
      CHECK(final_d[r].w <= 1.25 * p.w);
      MESSAGE("oblique zeta " << zeta << ", Gear4 dt = t_c/" << steps[r] << " - CVODE at 2 t_c: |dv| "
              << sci(final_d[r].v) << " u0, |dw| " << sci(final_d[r].w) << " u0/R, |dx| "
              << sci(final_d[r].x / t_c) << " u0 t_c, |dtheta| " << sci(final_d[r].theta)
              << "; predicted spring bias |dv| " << sci(p.v) << ", |dw| " << sci(p.w)
              << "; remainder |dv| " << sci(residual[r].v) << ", |dw| " << sci(residual[r].w)
              << "; max over the run |dv| " << sci(traj.v) << ", |dw| " << sci(traj.w) << "; "
              << en.force_evaluations << " force evaluations");
    }
    // The difference shrinks with dt, at first order (the spring), and what is left after
    // the spring bias shrinks faster.
    for (int r = 0; r < 2; ++r) {
      const double pv = std::log2(final_d[r].v / final_d[r + 1].v);
      const double pw = std::log2(final_d[r].w / final_d[r + 1].w);
      const double px = std::log2(final_d[r].x / final_d[r + 1].x);
      const double pr = std::log2(residual[r].w / residual[r + 1].w);
      CHECK(final_d[r + 1].v < final_d[r].v);
      CHECK(final_d[r + 1].w < final_d[r].w);
      CHECK(pv > 0.8);
      CHECK(pv < 1.3);
      CHECK(pw > 0.8);
      CHECK(pw < 1.3);
      CHECK(px > 0.8);
      CHECK(px < 1.3);
      MESSAGE("oblique zeta " << zeta << ": observed order t_c/" << steps[r] << " -> t_c/"
              << steps[r + 1] << ": velocities " << pv << ", angular velocities " << pw
              << ", positions " << px << "; remainder after the spring bias (angular velocities) "
              << pr);
    }
  }
}

TEST_CASE("oblique: the engine's stick/slip/clipped states follow CVODE's regimes") {
  const TwoDiscSetup s = oblique(0.3);  // stick, slip, stick, slip, clipped, apart
  const double t_c = contact_time(s), dt = t_c / 200;
  std::vector<double> times;
  for (int k = 0; k <= 300; ++k) times.push_back(k * dt);
  const CvodeTrajectory cv = integrate_cvode(s, times);
  const EngineTrajectory en = run_engine(s, times, dt, kWidth);
  std::size_t mismatched = 0;
  double worst = 0.0;  // distance of a mismatch from the nearest CVODE event, in dt
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (cv.samples[k].regime == en.samples[k].regime) continue;
    ++mismatched;
    double nearest = 1e300;
    for (const RegimeChange& c : cv.changes) nearest = std::min(nearest, std::fabs(c.t - times[k]));
    worst = std::max(worst, nearest / dt);
  }
  // The engine switches at the first step past an event (the contact opens one step late
  // at most, Coulomb is tested on the predicted state).
  CHECK(worst <= 2.0);
  // Slip -> stick is not "v_t changes sign": while unloading the contact keeps sliding
  // until s v_t = mu f_n' / k_t. Where v_t changed sign, CVODE and the engine both slide.
  const TwoDiscModel model(s);
  REQUIRE(cv.changes.size() >= 2);
  REQUIRE(cv.changes[1].to == Regime::stick);
  double t_reverse = -1.0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (times[k] <= cv.changes[0].t || times[k] >= cv.changes[1].t) continue;
    const auto y = model.state_vector(cv.samples[k].disc, 0.0);
    // Slip sign: f_t = -s mu f_n.
    const double sign = cv.samples[k].f_t < 0.0 ? 1.0 : -1.0;
    if (t_reverse < 0.0 && sign * model.kinematics(y.data()).vt <= 0.0) t_reverse = times[k];
  }
  REQUIRE(t_reverse > 0.0);
  const double lead = (cv.changes[1].t - t_reverse) / dt;
  CHECK(lead > 4.0);
  for (std::size_t k = 0; k < times.size(); ++k)
    if (times[k] > t_reverse + 2 * dt && times[k] < cv.changes[1].t - 2 * dt)
      CHECK(en.samples[k].regime == Regime::slip);
  MESSAGE("regimes at every step of t_c/200: " << mismatched << " of " << times.size()
          << " samples differ, all within " << worst << " dt of a CVODE event; v_t reversed "
          << lead << " dt before the contact sticks again (engine slides meanwhile too)");
}

TEST_CASE("CVODE reference: momentum, angular momentum, events independent of the output grid") {
  const TwoDiscSetup s = oblique(0.3);
  const TwoDiscModel model(s);
  const double t_c = contact_time(s);
  std::vector<double> dense;
  for (int k = 0; k <= 2000; ++k) dense.push_back(k * 2.0 * t_c / 2000.0);
  const CvodeTrajectory a = integrate_cvode(s, dense);
  const CvodeTrajectory b = integrate_cvode(s, {2.0 * t_c});
  auto momenta = [&](const TrajectorySample& x, double& px, double& py, double& l) {
    px = py = l = 0.0;
    for (std::size_t i = 0; i < 2; ++i) {
      const DiscState& d = x.disc[i];
      px += model.mass(i) * d.vx;
      py += model.mass(i) * d.vy;
      l += model.mass(i) * (d.x * d.vy - d.y * d.vx) + model.inertia(i) * d.omega;
    }
  };
  double px0, py0, l0, worst_p = 0.0, worst_l = 0.0;
  momenta(a.samples.front(), px0, py0, l0);
  for (const TrajectorySample& x : a.samples) {
    double px, py, l;
    momenta(x, px, py, l);
    worst_p = std::max({worst_p, std::fabs(px - px0), std::fabs(py - py0)});
    worst_l = std::max(worst_l, std::fabs(l - l0));
  }
  // Exact invariants of the model (midpoint lever arms): only integration error remains.
  CHECK(worst_p < 1e-12);
  CHECK(worst_l < 1e-9);
  // The regime changes must not depend on where the output times fall.
  REQUIRE(a.changes.size() == b.changes.size());
  for (std::size_t k = 0; k < a.changes.size(); ++k) {
    CHECK(a.changes[k].to == b.changes[k].to);
    CHECK(std::fabs(a.changes[k].t - b.changes[k].t) < 1e-8 * t_c);
  }
  CHECK(difference(a.samples.back(), b.samples.back()).v < 1e-8);
  MESSAGE("CVODE invariants over 2001 outputs: |d momentum| " << sci(worst_p) << ", |d angular momentum| "
          << sci(worst_l) << "; " << a.changes.size() << " regime changes, same with 1 output");
}

TEST_CASE("cross-check input is validated") {
  TwoDiscSetup s = oblique(0.3);
  s.contact.clip_normal = false;
  CHECK_THROWS_AS(integrate_cvode(s, {1e-3}), Error);
  s = oblique(0.3);
  s.contact.coulomb = dem::CoulombNormal::elastic;
  CHECK_THROWS_AS(integrate_cvode(s, {1e-3}), Error);
  s = oblique(0.3);
  CHECK_THROWS_AS(integrate_cvode(s, {2e-3, 1e-3}), Error);
  const double dt = contact_time(s) / 50;
  CHECK_THROWS_AS(run_engine(s, {1.5 * dt}, dt, kWidth), Error);
  CHECK_THROWS_AS(HeadOnExact{s}, Error);  // spinning, tangential motion
  TwoDiscSetup gap = head_on(0.3);
  gap.disc[1].x += 0.01;  // not touching at t = 0
  CHECK_THROWS_AS(HeadOnExact{gap}, Error);
  CHECK_NOTHROW(HeadOnExact{head_on(0.3)});
  TwoDiscSetup other_law = head_on(0.3);
  other_law.contact.normal_law = 1;  // not the linear spring: no such closed form
  CHECK_THROWS_WITH(HeadOnExact{other_law}, doctest::Contains("contact.normal_law"));
}
