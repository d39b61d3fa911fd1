// Integrators: restitution of a head-on collision, observed convergence orders on a damped
// linear oscillator, and the stability limits (analysis vs. accept/refuse vs. behaviour).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/error.hpp"
#include "dem/engine.hpp"
#include "dem/timestep.hpp"
#include "helpers.hpp"

using namespace gsr::dem;

namespace {

const char* scheme_name(Scheme s, VerletVelocity v) {
  if (s == Scheme::gear4) return "gear4";
  return v == VerletVelocity::extrapolated ? "vv-extrapolated" : "vv-half-step";
}

// Two equal discs (R = 0.5, m = pi/4, m_eff = pi/8) touching exactly at t = 0 (delta = 0,
// a step boundary) and approaching at relative speed 1, no gravity, k_n = 1000.
struct Collision {
  double e_interpolated = 0;  // separation speed when delta returns to 0 (Taylor root)
  double duration = 0;        // time of that root
  double e_final = 0;         // separation speed once the discs are apart (what the run gives)
  double omega = 0;
};

Collision collide(double zeta, bool clip, Scheme scheme, VerletVelocity vv, double steps_per_tc) {
  Packing p;
  p.width = 100.0;
  p.add(0.5, 10.0, 5.0, false, 0.5, 0.0);
  p.add(0.5, 11.0, 5.0, false, -0.5, 0.0);
  EngineParams e;
  e.gravity = 0.0;
  e.contact.k_n = 1000.0;
  e.contact.k_t = 500.0;
  e.contact.zeta = zeta;
  e.contact.clip_normal = clip;
  e.scheme = scheme;
  e.verlet_velocity = vv;
  const double m_eff = pi / 8.0;
  e.dt = undamped_contact_time(e.contact.k_n, m_eff) / steps_per_tc;
  Engine eng(p, e);
  Collision c;
  c.omega = std::sqrt(e.contact.k_n / m_eff);
  const double h = e.dt;
  bool found = false;
  for (int n = 0; n < 100000; ++n) {
    const EngineSnapshot s = eng.snapshot();
    eng.step();
    const double gap = eng.x(1) - eng.x(0) - 1.0;  // -delta
    if (!found && gap > 0.0) {
      // The contact ended within this step: root of the state polynomial of the previous
      // (last in-contact) state, u(s) = sum_k U_k s^k, s in [0, 1].
      double u[4];
      for (int k = 0; k < 4; ++k) u[k] = s.x[k][1] - s.x[k][0];
      u[0] -= 1.0;
      double r = 0.5;
      for (int it = 0; it < 50; ++it) {
        const double f = ((u[3] * r + u[2]) * r + u[1]) * r + u[0];
        const double df = (3.0 * u[3] * r + 2.0 * u[2]) * r + u[1];
        r -= f / df;
      }
      c.duration = (double(n) + r) * h;
      c.e_interpolated = ((3.0 * u[3] * r + 2.0 * u[2]) * r + u[1]) / h;  // speed / v0 (= 1)
      found = true;
    }
    if (found && eng.touching_contacts() == 0 && gap > 0.05) break;
  }
  REQUIRE(found);
  c.e_final = eng.vx(1) - eng.vx(0);
  return c;
}

// Analytic restitution of the clipped law: the force k delta + c delta' reaches 0 when
// delta'' = 0, at w_d t* = atan2(2 z sqrt(1-z^2), 2 z^2 - 1) (z < 1/sqrt 2); then no force.
double clipped_restitution(double z) {
  const double wd = std::sqrt(1.0 - z * z);  // in units of w
  const double ts = std::atan2(2.0 * z * wd, 2.0 * z * z - 1.0) / wd;
  return -std::exp(-z * ts) * (std::cos(wd * ts) - z / wd * std::sin(wd * ts));
}

}  // namespace

TEST_CASE("Head-on collision: restitution and contact duration of the linear spring-dashpot") {
  // Data: damping ratio -> analytic e = exp(-pi z / sqrt(1 - z^2)), duration pi/(w sqrt(1-z^2)).
  for (double z : {0.1, 0.5}) {
    CAPTURE(z);
    const double e_exact = std::exp(-pi * z / std::sqrt(1.0 - z * z));
    const Collision c =
        collide(z, /*clip=*/false, Scheme::gear4, VerletVelocity::extrapolated, 50.0);
    const double t_exact = pi / (c.omega * std::sqrt(1.0 - z * z));
    std::printf("collision z=%.1f unclipped gear dt=tc/50: e_interp=%.8f (exact %.8f, err %.2e)"
                " duration rel err %.2e; e_final=%.6f (err %.2e)\n",
                z, c.e_interpolated, e_exact, c.e_interpolated - e_exact,
                c.duration / t_exact - 1.0, c.e_final, c.e_final - e_exact);
    CHECK(std::fabs(c.e_interpolated - e_exact) < 1e-4);
    CHECK(std::fabs(c.duration / t_exact - 1.0) < 1e-3);
    // The run's own outgoing speed also sees the jump of the dashpot force at the end of the
    // contact (inside a step): an O(z w dt) error, measured and bounded here.
    CHECK(std::fabs(c.e_final - e_exact) < 0.05 * z);
  }
}

TEST_CASE("Head-on collision with the clipped (default) law") {
  for (double z : {0.1, 0.5}) {
    CAPTURE(z);
    const double e_clip = clipped_restitution(z);
    const double e_linear = std::exp(-pi * z / std::sqrt(1.0 - z * z));
    const Collision c = collide(z, /*clip=*/true, Scheme::gear4, VerletVelocity::extrapolated, 50.0);
    std::printf("collision z=%.1f clipped gear dt=tc/50: e_final=%.8f (clipped-law exact %.8f, "
                "err %.2e; unclipped law %.6f)\n",
                z, c.e_final, e_clip, c.e_final - e_clip, e_linear);
    CHECK(e_clip > e_linear);  // no pull at the end: the clipped law restitutes more
    CHECK(std::fabs(c.e_final - e_clip) < 1e-3);
  }
}

namespace {

// A disc of mass m resting on a fixed disc under gravity, released at delta = 0 from rest:
// delta'' = g - w^2 delta - 2 z w delta', delta(0) = delta'(0) = 0 (the contact never opens).
// Returns max |delta(t) - exact| / delta_eq over the steps up to T = 6 t_c (3 periods).
double oscillator_error(Scheme scheme, VerletVelocity vv, double steps_per_tc, double z) {
  Packing p;
  p.width = 10.0;
  p.add(0.5, 5.0, 0.0, true);
  p.add(0.5, 5.0, 1.0, false);
  EngineParams e;
  e.gravity = 1.0;
  e.contact.k_n = 100.0;
  e.contact.k_t = 50.0;
  e.contact.zeta = z;
  e.contact.clip_normal = false;
  e.scheme = scheme;
  e.verlet_velocity = vv;
  const double m = pi * 0.25;
  const double w = std::sqrt(e.contact.k_n / m);
  const double t_c = pi / w;
  e.dt = t_c / steps_per_tc;
  Engine eng(p, e);
  const std::size_t steps = std::size_t(6.0 * steps_per_tc + 0.5);  // T = 6 t_c
  const double d_eq = m * 1.0 / e.contact.k_n;
  const double wd = w * std::sqrt(1.0 - z * z);
  double worst = 0.0;
  for (std::size_t k = 1; k <= steps; ++k) {
    eng.step();
    const double t = double(k) * e.dt;
    const double exact =
        d_eq * (1.0 - std::exp(-z * w * t) *
                          (std::cos(wd * t) + z / std::sqrt(1.0 - z * z) * std::sin(wd * t)));
    worst = std::max(worst, std::fabs(1.0 - eng.y(1) - exact) / d_eq);
  }
  return worst;
}

double fitted_order(Scheme scheme, VerletVelocity vv, double z) {
  // Least-squares slope of log(error) against log(dt) over dt = t_c/25 ... t_c/200.
  const double n[] = {25, 50, 100, 200};
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (double k : n) {
    const double err = oscillator_error(scheme, vv, k, z);
    const double lx = std::log(1.0 / k), ly = std::log(err);
    std::printf("  %s z=%.1f dt=tc/%g: rel. error %.3e\n", scheme_name(scheme, vv), z, k, err);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  const double m = 4.0;
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

}  // namespace

TEST_CASE("Observed convergence orders on a damped linear oscillator") {
  for (double z : {0.3, 0.7}) {
    CAPTURE(z);
    const double gear = fitted_order(Scheme::gear4, VerletVelocity::extrapolated, z);
    const double vve = fitted_order(Scheme::velocity_verlet, VerletVelocity::extrapolated, z);
    const double vvh = fitted_order(Scheme::velocity_verlet, VerletVelocity::half_step, z);
    std::printf("orders z=%.1f: gear %.3f, vv-extrapolated %.3f, vv-half-step %.3f\n", z, gear,
                vve, vvh);
    CHECK(gear > 2.7);
    CHECK(gear < 3.3);
    CHECK(vve > 1.8);
    CHECK(vve < 2.2);
    CHECK(vvh > 0.8);
    CHECK(vvh < 1.2);
  }
}

TEST_CASE("Starting the Gear scheme with q3 = 0 degrades it to second order") {
  // Same oscillator, but q3 forced to 0 after start-up through a snapshot.
  auto err = [](double k) {
    Packing p;
    p.width = 10.0;
    p.add(0.5, 5.0, 0.0, true);
    p.add(0.5, 5.0, 1.0, false);
    EngineParams e;
    e.contact.k_n = 100.0;
    e.contact.k_t = 50.0;
    e.contact.zeta = 0.3;
    e.contact.clip_normal = false;
    const double m = pi * 0.25, w = std::sqrt(100.0 / m);
    e.dt = pi / w / k;
    EngineSnapshot s = Engine(p, e).snapshot();
    for (auto* d : {&s.x, &s.y, &s.theta}) std::fill((*d)[3].begin(), (*d)[3].end(), 0.0);
    Engine eng(s, e);
    const std::size_t steps = std::size_t(6.0 * k + 0.5);
    eng.run(steps);
    const double t = double(steps) * e.dt, z = 0.3, d_eq = m / 100.0, wd = w * std::sqrt(1 - z * z);
    const double exact = d_eq * (1 - std::exp(-z * w * t) * (std::cos(wd * t) +
                                                             z / std::sqrt(1 - z * z) * std::sin(wd * t)));
    return std::fabs(1.0 - eng.y(1) - exact) / d_eq;
  };
  const double order = std::log(err(50) / err(200)) / std::log(4.0);
  std::printf("gear with q3(0) = 0: order %.3f\n", order);
  CHECK(order < 2.3);
  CHECK(order > 1.7);
}

TEST_CASE("Stability limits: known values, monotone in the damping ratio") {
  const double vv0 = stability_limit(Scheme::velocity_verlet, VerletVelocity::extrapolated, 0.0);
  CHECK(vv0 == doctest::Approx(2.0).epsilon(1e-9));  // leapfrog: w dt < 2
  double prev_g = 1e9, prev_v = 1e9, prev_h = 1e9;
  for (double z : {0.0, 0.25, 0.5, 1.0, 2.0}) {
    const double g = stability_limit(Scheme::gear4, VerletVelocity::extrapolated, z);
    const double v = stability_limit(Scheme::velocity_verlet, VerletVelocity::extrapolated, z);
    const double h = stability_limit(Scheme::velocity_verlet, VerletVelocity::half_step, z);
    std::printf("stability limit w*dt: zeta=%.2f gear %.6f vv-extrapolated %.6f vv-half %.6f\n",
                z, g, v, h);
    CHECK(g < prev_g);
    CHECK(v < prev_v);
    CHECK(h < prev_h);
    prev_g = g;
    prev_v = v;
    prev_h = h;
  }
}

TEST_CASE("The stability analysis matches the behaviour of the integrator") {
  // A 1-dof oscillator stepped by the Integrator itself 5000 times at 0.99 and 1.01 x limit.
  for (Scheme s : {Scheme::gear4, Scheme::velocity_verlet}) {
    for (double z : {0.0, 0.5, 1.0}) {
      const double lim = stability_limit(s, VerletVelocity::extrapolated, z);
      auto amplitude = [&](double wh) {
        const Integrator integ(s, VerletVelocity::extrapolated, 1.0);
        double q[4] = {1.0, 0.0, 0.0, 0.0};
        const std::uint8_t mobile = 0;  // the fixed flag: not fixed
        const double one = 1.0;
        Coordinate c{&q[0], &q[1], &q[2], &q[3]};
        double v = 0.0, peak = 0.0;
        for (int k = 0; k < 20000 && peak < 1e6; ++k) {
          integ.predict(c, &v, &mobile, 1);
          const double f = -wh * wh * q[0] - 2.0 * z * wh * v;
          integ.correct(c, &f, &one, 0.0, &one, 1);
          if (k > 1000) peak = std::max(peak, std::fabs(q[0]));
        }
        return peak;
      };
      CAPTURE(int(s));
      CAPTURE(z);
      CHECK(amplitude(0.99 * lim) < 10.0);
      CHECK(amplitude(1.01 * lim) > 1e6);
    }
  }
}

TEST_CASE("A time step just below the limit is accepted, just above refused") {
  Packing p;
  p.width = 100.0;
  p.add(0.5, 10.0, 5.0, false, 0.5, 0.0);
  p.add(0.5, 11.0, 5.0, false, -0.5, 0.0);
  EngineParams e;
  e.gravity = 0.0;
  e.contact.k_n = 1000.0;
  e.contact.zeta = 1.0;
  const double m_eff = pi / 8.0, w = std::sqrt(1000.0 / m_eff);
  // The two modes, written out: the normal one at zeta, the undamped tangential one
  // (inverse mass 3 / m_eff), both times the packing factor (timestep.cpp).
  auto dt_max = [&](Scheme s, double k_t, bool& tangential) {
    const double f = kPackingStabilityFactor;
    const double normal = f * stability_limit(s, VerletVelocity::extrapolated, 1.0) / w;
    const double wt = std::sqrt(3.0 * k_t / m_eff);
    const double tang = f * stability_limit(s, VerletVelocity::extrapolated, 0.0) / wt;
    tangential = tang < normal;
    return std::min(normal, tang);
  };
  // One value pinned: Gear at zeta = 1, enforced w dt = 0.5 x 0.263275 (docs/stability.md).
  CHECK(kPackingStabilityFactor * stability_limit(Scheme::gear4, VerletVelocity::extrapolated, 1.0) ==
        doctest::Approx(0.5 * 0.263275).epsilon(1e-5));
  for (double k_t : {0.0, 500.0, 1e5}) {  // none, the paper's k_n / 2, far stiffer than k_n
    e.contact.k_t = k_t;
    for (Scheme s : {Scheme::gear4, Scheme::velocity_verlet}) {
      e.scheme = s;
      bool tangential = false;
      const double limit = dt_max(s, k_t, tangential);
      CAPTURE(k_t);
      CAPTURE(int(s));
      CHECK(tangential == (k_t > 1000.0));  // the normal mode binds at zeta = 1 unless k_t >> k_n
      e.dt = 0.999 * limit;
      CHECK_NOTHROW(Engine(p, e));
      e.dt = 1.001 * limit;
      try {
        Engine eng(p, e);
        FAIL("a time step above the limit was accepted");
      } catch (const gsr::Error& err) {
        CHECK(err.kind() == gsr::ErrorKind::bad_input);
        CHECK(err.context().key == "dt");
        const std::string msg = err.what();
        CHECK(msg.find("omega*dt") != std::string::npos);
        CHECK(msg.find("limit") != std::string::npos);
        CHECK(msg.find(tangential ? "tangential" : "normal") != std::string::npos);
      }
    }
  }
}
