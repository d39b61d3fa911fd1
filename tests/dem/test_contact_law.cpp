// Contact law: Coulomb stick/slip and spring truncation (a table of loadings), Newton's
// third law and angular momentum per contact, the periodic boundary, and the contact loop
// (two pairs at a time) against a plain pair-by-pair scalar loop kept here, bit for bit.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/engine.hpp"
#include "helpers.hpp"

using namespace gsr::dem;

namespace {

// Dyadic numbers so that sticking loads are exact: each evaluation adds
// k_t * v_t * dt = 512 * 1 * 2^-10 = 0.5 to |f_t|; f_n = 1024 * 2^-6 = 16, mu f_n = 8.
ContactCoefficients coulomb_params() {
  ContactCoefficients p;
  p.k_n = 1024.0;
  p.k_t = 512.0;
  p.mu = 0.5;
  p.zeta = 0.0;  // no dashpot: f_n = k_n delta exactly
  return p;
}

struct LoadCase {
  const char* name;
  int forward;        // evaluations with v_t = +1
  int backward;       // then evaluations with v_t = -1
  double f_t;         // expected |f_t| after them
  bool sliding;       // expected flag after the last evaluation
  double spring;      // expected |s|
};

}  // namespace

TEST_CASE("Coulomb: sticks below mu f_n, slides at exactly mu f_n, spring truncated") {
  const double dt = 0x1.0p-10, delta = 0x1.0p-6;
  // Elastic loading (0.5 per step) reaches the cap 8 at 16 steps; beyond, slip at 8 with
  // the spring held at mu f_n / k_t = 1/64; reversal unloads elastically from the cap.
  const LoadCase cases[] = {
      {"below the cap", 10, 0, 5.0, false, 5.0 / 512.0},
      {"exactly at the cap sticks", 16, 0, 8.0, false, 8.0 / 512.0},
      {"one step beyond slides", 17, 0, 8.0, true, 8.0 / 512.0},
      {"long slip stays at the cap", 40, 0, 8.0, true, 8.0 / 512.0},
      {"reversal unloads elastically", 40, 1, 7.5, false, 7.5 / 512.0},
      {"reversal to the opposite cap", 40, 33, 8.0, true, 8.0 / 512.0},
  };
  const ContactCoefficients p = coulomb_params();
  for (const LoadCase& c : cases) {
    CAPTURE(c.name);
    ContactRecord rec;
    ContactForce f;
    // j above i (n = +y), tangent t = (-1, 0); move j's contact point along +x.
    for (int k = 0; k < c.forward + c.backward; ++k) {
      const double v = k < c.forward ? 1.0 : -1.0;
      f = evaluate_contact(p, 0.0, 1.0, delta, 0.5, 0.5, v, 0.0, 0.0, 0.0, dt, rec);
    }
    CHECK(f.f_n == 16.0);
    CHECK(std::fabs(f.fx) == doctest::Approx(c.f_t).epsilon(1e-14));
    CHECK(f.fy == 16.0);
    CHECK(bool(rec.sliding) == c.sliding);
    CHECK(std::fabs(rec.xi) == doctest::Approx(c.spring).epsilon(1e-14));
    // The friction opposes the relative displacement stored in the spring.
    double sx = 0.0, sy = 0.0;
    spring_vector(rec, 0.0, 1.0, sx, sy);
    CHECK(sy == 0.0);
    CHECK(f.fx * sx < 0.0);
  }
}

TEST_CASE("Trapezoid spring: h (v_t(t) + v_t(t+h)) / 2, the rectangle rule at the first evaluation") {
  ContactCoefficients p = coulomb_params();
  p.mu = 100.0;  // no slip
  p.tangential_spring = TangentialSpring::trapezoid;
  const double dt = 0x1.0p-10, delta = 0x1.0p-6;
  ContactRecord rec, rect;  // rect: the same velocities under the rectangle law
  ContactCoefficients r = p;
  r.tangential_spring = TangentialSpring::rectangle;
  // j above i (n = +y), t = (-1, 0): v_t = -dvx. Dyadic velocities: every sum is exact.
  double expected = 0.0, expected_rect = 0.0, v_before = 0.0;
  for (int k = 0; k < 8; ++k) {
    const double v_t = 1.0 + 0.25 * k;
    evaluate_contact(p, 0.0, 1.0, delta, 0.5, 0.5, -v_t, 0.0, 0.0, 0.0, dt, rec);
    evaluate_contact(r, 0.0, 1.0, delta, 0.5, 0.5, -v_t, 0.0, 0.0, 0.0, dt, rect);
    expected += k == 0 ? dt * v_t : 0.5 * dt * (v_before + v_t);
    expected_rect += dt * v_t;
    v_before = v_t;
    rec.touching = rect.touching = 1;  // as the contact loop marks it after the evaluation
    CAPTURE(k);
    CHECK(rec.xi == expected);
    CHECK(rec.vt_previous == v_t);
    CHECK(rect.xi == expected_rect);
    CHECK(rect.vt_previous == 0.0);  // the rectangle law keeps no v_t
  }
  // A linear v_t(t) is integrated exactly after the first step: the two differ by the
  // first step's h (v_t(h) - v_t(0)) / 2 plus h/2 v_t at each end.
  CHECK(rec.xi < rect.xi);
  // dt_inc = 0 reads the spring without advancing it.
  ContactRecord copy = rec;
  evaluate_contact(p, 0.0, 1.0, delta, 0.5, 0.5, -5.0, 0.0, 0.0, 0.0, 0.0, copy);
  CHECK(copy.xi == rec.xi);
}

TEST_CASE("Trapezoid spring: after a slip the next step starts from the capped spring and the slipping v_t") {
  ContactCoefficients p = coulomb_params();  // cap mu f_n = 8, |xi| <= 1/64
  p.tangential_spring = TangentialSpring::trapezoid;
  const double dt = 0x1.0p-10, delta = 0x1.0p-6;
  ContactRecord rec;
  rec.touching = 1;
  rec.xi = 0x1.0p-6;   // at the cap
  rec.vt_previous = 1.0;
  // v_t = -1 (dvx = +1): the spring + h (1 - 1) / 2 stays at the cap: sticks.
  evaluate_contact(p, 0.0, 1.0, delta, 0.5, 0.5, 1.0, 0.0, 0.0, 0.0, dt, rec);
  CHECK(rec.sliding == 0);
  CHECK(rec.xi == 0x1.0p-6);
  CHECK(rec.vt_previous == -1.0);
  // v_t = 3: + h (-1 + 3) / 2 goes beyond the cap: slips, spring truncated, v_t kept.
  evaluate_contact(p, 0.0, 1.0, delta, 0.5, 0.5, -3.0, 0.0, 0.0, 0.0, dt, rec);
  CHECK(rec.sliding == 1);
  CHECK(rec.xi == 0x1.0p-6);
  CHECK(rec.vt_previous == 3.0);
  // v_t = -5: from the cap by h (3 - 5) / 2 = -h: unloads elastically.
  evaluate_contact(p, 0.0, 1.0, delta, 0.5, 0.5, 5.0, 0.0, 0.0, 0.0, dt, rec);
  CHECK(rec.sliding == 0);
  CHECK(rec.xi == 0x1.0p-6 - dt);
}

TEST_CASE("Coulomb cap uses the total normal force by default, k_n delta on request") {
  ContactCoefficients p = coulomb_params();
  p.zeta = 0.5;  // dashpot on
  const double delta = 0x1.0p-6, vn = -0.1;  // closing: dashpot adds to the repulsion
  ContactRecord a, b;
  a.damping = b.damping = damping_coefficient(p, 1.0);
  a.xi = b.xi = 1.0;  // a spring far above any cap: both slide
  const ContactForce ft = evaluate_contact(p, 0.0, 1.0, delta, 0.5, 0.5, 0.0, vn, 0.0, 0.0, 0.0, a);
  p.coulomb = CoulombNormal::elastic;
  const ContactForce fe = evaluate_contact(p, 0.0, 1.0, delta, 0.5, 0.5, 0.0, vn, 0.0, 0.0, 0.0, b);
  const double fn_total = 16.0 + a.damping * 0.1;
  CHECK(ft.f_n == doctest::Approx(fn_total).epsilon(1e-15));
  CHECK(std::fabs(ft.f_t) == doctest::Approx(0.5 * fn_total).epsilon(1e-14));
  CHECK(std::fabs(fe.f_t) == doctest::Approx(0.5 * 16.0).epsilon(1e-14));
}

TEST_CASE("Normal force: clipped at zero by default, attractive dashpot when unclipped") {
  ContactCoefficients p = coulomb_params();
  p.zeta = 1.0;
  ContactRecord r;
  r.damping = damping_coefficient(p, 1.0);  // 2 sqrt(1024) = 64
  CHECK(r.damping == 64.0);
  // Opening fast at a small overlap: k delta - c v_n = 16 - 64 < 0.
  ContactForce f = evaluate_contact(p, 0.0, 1.0, 0x1.0p-6, 0.5, 0.5, 0.0, 1.0, 0.0, 0.0, 0.0, r);
  CHECK(f.f_n == 0.0);
  p.clip_normal = false;
  f = evaluate_contact(p, 0.0, 1.0, 0x1.0p-6, 0.5, 0.5, 0.0, 1.0, 0.0, 0.0, 0.0, r);
  CHECK(f.f_n == -48.0);
}

TEST_CASE("Effective mass and damping coefficients") {
  CHECK(effective_mass(2.0, false, 2.0, false) == 1.0);
  CHECK(effective_mass(2.0, true, 3.0, false) == 3.0);  // fixed grain: the mobile one's mass
  CHECK(effective_mass(2.0, false, 3.0, true) == 2.0);
  ContactCoefficients p;
  p.k_n = 100.0;
  p.zeta = 0.5;
  CHECK(damping_coefficient(p, 4.0) == doctest::Approx(2.0 * 0.5 * 20.0));
  CHECK(damping_ratio(p, 4.0) == doctest::Approx(0.5));
  const ContactCoefficients l = ContactCoefficients::lammps_hooke_history(100.0, 50.0, 0.5, 1.0);
  CHECK(l.gamma_n == doctest::Approx(20.0));
  CHECK(damping_ratio(l, 1.0) == doctest::Approx(1.0));  // critical for the smallest pair
  CHECK(damping_ratio(l, 4.0) == doctest::Approx(2.0));  // overdamped for heavier pairs
}

TEST_CASE("Newton's third law and angular momentum balance per contact") {
  std::mt19937_64 g(42);
  auto u = [&] { return test::uniform(g); };
  ContactCoefficients p;
  p.k_n = 1000.0;
  p.k_t = 700.0;
  p.mu = 0.5;
  p.zeta = 0.7;
  for (LeverArm lever : {LeverArm::overlap_midpoint, LeverArm::radius}) {
    p.lever = lever;
    double worst = 0.0, scale = 0.0;
    for (int k = 0; k < 200; ++k) {
      const double ri = 0.5 + 0.5 * u(), rj = 0.5 + 0.5 * u();
      const double delta = 0.05 * u() * std::min(ri, rj);
      const double ang = 6.283185307179586 * u();
      const double nx = std::cos(ang), ny = std::sin(ang);
      const double xi = 10.0 * u(), yi = 10.0 * u();
      const double d = ri + rj - delta;
      const double xj = xi + d * nx, yj = yi + d * ny;
      ContactRecord rec;
      rec.damping = damping_coefficient(p, 0.3);
      rec.xi = 0.01 * (u() - 0.5);
      const ContactForce f =
          evaluate_contact(p, nx, ny, delta, ri, rj, u() - 0.5, u() - 0.5, u() - 0.5, u() - 0.5,
                           1e-3, rec);
      // Force on j is f, on i exactly -f (the loop applies the same numbers with both signs).
      // Total torque about the origin: x_i x (-f) + x_j x f + tau_i + tau_j.
      const double l = (xj - xi) * f.fy - (yj - yi) * f.fx + f.torque_i + f.torque_j;
      worst = std::max(worst, std::fabs(l));
      scale = std::max(scale, std::fabs(f.f_t) * (ri + rj));
    }
    CAPTURE(int(lever));
    if (lever == LeverArm::overlap_midpoint)
      CHECK(worst < 1e-13 * scale);
    else
      CHECK(worst > 1e-4 * scale);  // R arms leave delta * f_t: the check can tell them apart
  }
}

TEST_CASE("A contact across the periodic boundary gives the unwrapped force") {
  // Two discs touching across x = 0 / x = W, and the same pair shifted into the middle.
  auto run = [](double shift) {
    Packing p;
    p.width = 20.0;
    p.add(0.5, std::fmod(0.2 + shift, 20.0), 1.0, false, 0.3, -0.1, 0.5);
    p.add(0.7, std::fmod(20.0 - 0.9 + shift, 20.0), 1.1, false, -0.2, 0.05, -0.3);
    EngineParams e;
    e.gravity = 0.0;
    e.contact.k_n = 1000.0;
    e.contact.k_t = 500.0;
    e.contact.zeta = 0.5;
    e.dt = 1e-3;
    Engine eng(p, e);
    eng.run(20);
    REQUIRE(eng.touching_contacts() == 1);
    return eng;
  };
  const Engine a = run(0.0), b = run(10.0);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(a.force_x()[i] == doctest::Approx(b.force_x()[i]).epsilon(1e-9));
    CHECK(a.force_y()[i] == doctest::Approx(b.force_y()[i]).epsilon(1e-9));
    CHECK(a.torque()[i] == doctest::Approx(b.torque()[i]).epsilon(1e-9));
    CHECK(a.vy(i) == doctest::Approx(b.vy(i)).epsilon(1e-9));
  }
  CHECK(std::fabs(a.force_x()[0]) > 1.0);  // there is a real force to compare
  CHECK(a.force_x()[0] == -a.force_x()[1]);
}

namespace {

// The law and the contact loop exactly as they were before the loop took two pairs at a
// time (lib/dem/contact_law.cpp at ce9381f, scalar, pair after pair), frozen here as the
// reference, with the trapezoid spring written out in the same scalar style: the engine's
// loop must reproduce them bit for bit.
ContactForce frozen_law(const ContactCoefficients& p, double nx, double ny, double delta, double r_i,
                        double r_j, double dvx, double dvy, double w_i, double w_j,
                        double dt_inc, bool first, ContactRecord& c) {
  const bool mid = p.lever == LeverArm::overlap_midpoint;
  const bool clip = p.clip_normal;
  const bool cap_on_total = p.coulomb == CoulombNormal::total;
  const bool trapezoid = p.tangential_spring == TangentialSpring::trapezoid;
  ContactForce f;
  const double a_i = mid ? r_i - 0.5 * delta : r_i;
  const double a_j = mid ? r_j - 0.5 * delta : r_j;
  const double tx = -ny, ty = nx;
  const double spin = a_i * w_i + a_j * w_j;
  const double vrx = dvx - spin * tx;
  const double vry = dvy - spin * ty;
  const double vn = vrx * nx + vry * ny;
  const double fn_elastic = p.k_n * delta;
  double fn = fn_elastic - c.damping * vn;
  if (clip && fn < 0.0) fn = 0.0;
  const double vt = vrx * tx + vry * ty;
  if (trapezoid) {
    // v_t(t): the previous evaluation's, or this one's at the contact's first evaluation.
    const double vt_start = first ? vt : c.vt_previous;
    c.xi = c.xi + (vt_start + vt) * (0.5 * dt_inc);
    c.vt_previous = vt;
  } else {
    c.xi += vt * dt_inc;
  }
  double ft = -p.k_t * c.xi;
  const double fn_cap = cap_on_total ? std::fabs(fn) : fn_elastic;
  const double ft_max = p.mu * fn_cap;
  const bool slip = std::fabs(ft) > ft_max;
  const double ft_capped = std::min(std::max(ft, -ft_max), ft_max);
  c.xi = slip ? -ft_capped / p.k_t : c.xi;
  ft = ft_capped;
  c.sliding = slip ? 1 : 0;
  f.fx = fn * nx + ft * tx;
  f.fy = fn * ny + ft * ty;
  f.torque_i = -a_i * ft;
  f.torque_j = -a_j * ft;
  f.f_n = fn;
  f.f_t = ft;
  return f;
}

// A pair-by-pair loop with the engine's order of sums, the law of one pair given: `law`
// (nx, ny, delta, r_i, r_j, dvx, dvy, w_i, w_j, dt_inc, first, record) -> ContactForce.
template <class Law>
void pair_by_pair_loop(const ContactCoefficients& p, std::vector<ContactRecord>& pairs, const ContactArrays& a,
                       double dt_inc, ContactEvents& ev, const Law& law) {
  std::uint32_t cur = ~0u;
  double fxi = 0.0, fyi = 0.0, tqi = 0.0;
  auto flush = [&] {
    if (cur == ~0u) return;
    a.fx[cur] += fxi;
    a.fy[cur] += fyi;
    a.torque[cur] += tqi;
  };
  ev.touching = ev.sliding = 0;
  for (ContactRecord& c : pairs) {
    const std::uint32_t i = c.i, j = c.j;
    const double dx = a.x[j] - a.x[i] + c.shift, dy = a.y[j] - a.y[i];
    const double rsum = a.radius[i] + a.radius[j];
    const double d2 = dx * dx + dy * dy;
    if (d2 > rsum * rsum) {
      if (c.touching) {
        ++ev.broken;
        c.touching = c.sliding = 0;
        c.xi = 0.0;
        if (p.tangential_spring == TangentialSpring::trapezoid) c.vt_previous = 0.0;
      }
      continue;
    }
    const bool first = !c.touching;
    if (!c.touching) {
      ++ev.made;
      c.touching = 1;
    }
    const double d = std::sqrt(d2), inv_d = 1.0 / d;
    const ContactForce f = law(dx * inv_d, dy * inv_d, rsum - d, a.radius[i], a.radius[j], a.vx[j] - a.vx[i],
                               a.vy[j] - a.vy[i], a.w[i], a.w[j], dt_inc, first, c);
    if (i != cur) {
      flush();
      cur = i;
      fxi = fyi = tqi = 0.0;
    }
    fxi -= f.fx;
    fyi -= f.fy;
    tqi += f.torque_i;
    a.fx[j] += f.fx;
    a.fy[j] += f.fy;
    a.torque[j] += f.torque_j;
    ++ev.touching;
    ev.sliding += c.sliding;
  }
  flush();
}

void frozen_loop(const ContactCoefficients& p, std::vector<ContactRecord>& pairs, const ContactArrays& a,
                 double dt_inc, ContactEvents& ev) {
  pair_by_pair_loop(p, pairs, a, dt_inc, ev,
                    [&](double nx, double ny, double delta, double r_i, double r_j, double dvx, double dvy,
                        double w_i, double w_j, double dt, bool first, ContactRecord& c) {
                      return frozen_law(p, nx, ny, delta, r_i, r_j, dvx, dvy, w_i, w_j, dt, first, c);
                    });
}

// The same loop on evaluate_contact, the one-pair entry point, for any law of the lists.
void one_pair_loop(const ContactCoefficients& p, std::vector<ContactRecord>& pairs, const ContactArrays& a,
                   double dt_inc, ContactEvents& ev) {
  pair_by_pair_loop(p, pairs, a, dt_inc, ev,
                    [&](double nx, double ny, double delta, double r_i, double r_j, double dvx, double dvy,
                        double w_i, double w_j, double dt, bool first, ContactRecord& c) {
                      c.touching = first ? 0 : 1;  // what evaluate_contact reads: a first evaluation
                      const ContactForce f = evaluate_contact(p, nx, ny, delta, r_i, r_j, dvx, dvy, w_i, w_j, dt, c);
                      c.touching = 1;
                      return f;
                    });
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Discs on a strip of a few rows, each disc paired with its next few neighbours in index
// order (runs of 1 to 6 pairs per i, so sums over i and j have many terms and cross the
// loop's blocks of 128 pairs), some pairs through the periodic boundary (shift != 0).
struct PairScene {
  std::vector<double> x, y, vx, vy, w, r;
  std::vector<ContactRecord> pairs;
};

PairScene pair_scene(std::size_t npairs, std::mt19937_64& g) {
  auto u = [&] { return test::uniform(g); };
  PairScene s;
  const double width = 1000.0;
  for (std::uint32_t i = 0; s.pairs.size() < npairs; ++i) {
    const int run = 1 + int(6.0 * u());
    for (int m = 1; m <= run && s.pairs.size() < npairs; ++m) {
      ContactRecord c;
      c.i = i;
      c.j = i + std::uint32_t(m);
      c.shift = u() < 0.1 ? width : 0.0;  // j's image is one width to the right
      c.damping = 20.0 * u();
      c.touching = u() < 0.5;
      c.xi = c.touching ? 0.05 * (u() - 0.5) : 0.0;
      // v_t(t) of the trapezoid; the rectangle law leaves it as it is.
      c.vt_previous = c.touching ? u() - 0.5 : 0.0;
      s.pairs.push_back(c);
    }
  }
  std::size_t n = 0;
  for (const ContactRecord& c : s.pairs) n = std::max<std::size_t>(n, c.j + 1);
  for (std::size_t k = 0; k < n; ++k) {
    s.r.push_back(0.5 + 0.5 * u());
    s.vx.push_back(u() - 0.5);
    s.vy.push_back(u() - 0.5);
    s.w.push_back(2.0 * (u() - 0.5));
  }
  // Each disc sits near its pair partners' contact distance from i: place j relative to i
  // for the first pair that names it, with a gap of -4 % .. +2 % of the radii.
  s.x.assign(n, 0.0);
  s.y.assign(n, 0.0);
  std::vector<bool> placed(n, false);
  placed[0] = true;
  for (const ContactRecord& c : s.pairs) {
    if (!placed[c.i]) {
      s.x[c.i] = s.x[c.i - 1] + 0.1;
      placed[c.i] = true;
    }
    if (placed[c.j]) continue;
    const double ang = 3.0 * (u() - 0.5);
    const double d = (s.r[c.i] + s.r[c.j]) * (0.96 + 0.06 * u());
    s.x[c.j] = s.x[c.i] + d * std::cos(ang) - c.shift;
    s.y[c.j] = s.y[c.i] + d * std::sin(ang);
    placed[c.j] = true;
  }
  return s;
}

// The contact loop and a pair-by-pair reference (frozen_loop, one_pair_loop) on the same
// scene: the records after each, their events, and how many forces, torques and record
// fields differ in their bits.
struct LoopRun {
  std::vector<ContactRecord> pairs, ref_pairs;
  ContactEvents ev, rev;
  int differ = 0;
};
using ReferenceLoop = void (*)(const ContactCoefficients&, std::vector<ContactRecord>&, const ContactArrays&, double,
                               ContactEvents&);
LoopRun run_against(const ContactCoefficients& p, const PairScene& scene, ReferenceLoop reference) {
  const std::size_t n = scene.x.size();
  LoopRun r{scene.pairs, scene.pairs, {}, {}, 0};
  std::vector<double> fx(n, 0.25), fy(n, -0.5), tq(n, 0.0);
  std::vector<double> rfx = fx, rfy = fy, rtq = tq;
  const ContactArrays a{scene.x.data(), scene.y.data(), scene.vx.data(), scene.vy.data(),
                        scene.w.data(), scene.r.data(), fx.data(), fy.data(), tq.data()};
  const ContactArrays ra{scene.x.data(), scene.y.data(), scene.vx.data(), scene.vy.data(),
                         scene.w.data(), scene.r.data(), rfx.data(), rfy.data(), rtq.data()};
  r.ev.made = r.rev.made = 3;  // made and broken accumulate over calls
  accumulate_contact_forces(p, r.pairs, a, 1e-3, r.ev);
  reference(p, r.ref_pairs, ra, 1e-3, r.rev);
  for (std::size_t i = 0; i < n; ++i)
    r.differ += !same_bits(fx[i], rfx[i]) + !same_bits(fy[i], rfy[i]) + !same_bits(tq[i], rtq[i]);
  for (std::size_t k = 0; k < r.pairs.size(); ++k)
    r.differ += !same_bits(r.pairs[k].xi, r.ref_pairs[k].xi) +
                !same_bits(r.pairs[k].vt_previous, r.ref_pairs[k].vt_previous) +
                (r.pairs[k].touching != r.ref_pairs[k].touching) + (r.pairs[k].sliding != r.ref_pairs[k].sliding);
  return r;
}

}  // namespace

TEST_CASE("The contact loop (two pairs at a time) reproduces the frozen scalar loop bit for bit") {
  std::mt19937_64 g(7);
  for (std::size_t npairs : {1u, 2u, 3u, 127u, 128u, 129u, 600u}) {
    const PairScene scene = pair_scene(npairs, g);
    for (int variant = 0; variant < 16; ++variant) {
      ContactCoefficients p;
      p.k_n = 1000.0;
      p.k_t = 500.0;
      p.mu = 0.3;
      p.lever = variant & 1 ? LeverArm::radius : LeverArm::overlap_midpoint;
      p.clip_normal = (variant & 2) == 0;
      p.coulomb = variant & 4 ? CoulombNormal::elastic : CoulombNormal::total;
      p.tangential_spring = variant & 8 ? TangentialSpring::trapezoid : TangentialSpring::rectangle;
      const LoopRun run = run_against(p, scene, frozen_loop);
      const auto& pairs = run.pairs;
      const ContactEvents &ev = run.ev, &rev = run.rev;
      CAPTURE(npairs);
      CAPTURE(variant);
      int differ = run.differ;
      CHECK(differ == 0);
      CHECK(ev.made == rev.made);
      CHECK(ev.broken == rev.broken);
      CHECK(ev.touching == rev.touching);
      CHECK(ev.sliding == rev.sliding);
      if (!(variant & 8))  // the rectangle law keeps no v_t
        for (std::size_t k = 0; k < pairs.size(); ++k)
          differ += !same_bits(pairs[k].vt_previous, scene.pairs[k].vt_previous);
      CHECK(differ == 0);
      if (npairs >= 127) {  // the scene mixes what it should
        CHECK(rev.touching > npairs / 4);
        CHECK(rev.touching < npairs);
        CHECK(rev.sliding > 0);
        CHECK(rev.broken > 3);
        CHECK(rev.made > 3);
      }
    }
  }
}

TEST_CASE("The contact loop reproduces evaluate_contact pair after pair for every normal and tangential law") {
  std::mt19937_64 g(11);
  std::size_t slid[TangentialLaws::size] = {};  // the scenes reach each law's Coulomb cap
  for (std::size_t npairs : {3u, 129u, 600u}) {
    const PairScene scene = pair_scene(npairs, g);
    for (std::uint8_t normal = 0; normal < NormalLaws::size; ++normal)
      for (std::uint8_t tangential = 0; tangential < TangentialLaws::size; ++tangential)
        for (int variant = 0; variant < 4; ++variant) {
          ContactCoefficients p;
          p.k_n = 1000.0;
          p.k_t = 500.0;
          p.mu = 0.3;
          p.normal_law = normal;
          p.tangential_law = tangential;
          p.lever = variant & 1 ? LeverArm::radius : LeverArm::overlap_midpoint;
          p.tangential_spring = variant & 2 ? TangentialSpring::trapezoid : TangentialSpring::rectangle;
          const LoopRun run = run_against(p, scene, one_pair_loop);
          const ContactEvents &ev = run.ev, &rev = run.rev;
          CAPTURE(npairs);
          CAPTURE(normal_law_name(normal));
          CAPTURE(part_name(TangentialLaws{}, tangential));
          CAPTURE(variant);
          CHECK(run.differ == 0);
          CHECK(ev.touching == rev.touching);
          CHECK(ev.sliding == rev.sliding);
          slid[tangential] += rev.sliding;
        }
  }
  for (std::size_t count : slid) CHECK(count > 0);
}

TEST_CASE("Coincident disc centres in the contact loop are a blow-up error") {
  std::vector<double> x{0.0, 1.0, 1.0}, y{0.0, 0.0, 0.0}, v(3, 0.0), r(3, 0.5), f(3, 0.0);
  std::vector<ContactRecord> pairs(2);
  pairs[0].i = 0;
  pairs[0].j = 1;
  pairs[1].i = 1;
  pairs[1].j = 2;  // same centre as disc 1
  ContactCoefficients p;
  p.k_n = 1000.0;
  p.k_t = 500.0;
  const ContactArrays a{x.data(), y.data(), v.data(), v.data(), v.data(),
                        r.data(), f.data(), f.data(), f.data()};
  ContactEvents ev;
  CHECK_THROWS_WITH(accumulate_contact_forces(p, pairs, a, 1e-3, ev),
                    doctest::Contains("coincident"));
}
