// The contact-law table (tests/data/contact_law_cases.yaml) against the CVODE reference
// models' own force evaluations, for the cases inside what each model covers:
//   PackingModel::contact_forces and rhs: clipped law with the cap on the total force,
//     any lever arm, periodic shifts and fixed discs, damping per pair; sticking contacts
//     pushing with a spring strictly inside the cap only (its single regime). Its spring
//     lead set to dt_inc makes the force use xi + dt_inc v_t, the engine's advanced spring.
//   TwoDiscModel::kinematics, contact_force, spring and rhs: two mobile discs without a
//     periodic image, damping by zeta or gamma_n from m = density pi R^2; every regime
//     (stick, slip, clipped), taken from the table and checked against the model's events.
// Both with the rectangle spring only: the models integrate d xi/dt = v_t in continuous
// time, which the engine's trapezoid cases (a step's v_t(t)) do not describe.
// Tolerance: 1e-12 of each result's scale (why: contact_law_cases.hpp).
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <vector>

#include "contact_law_cases.hpp"
#include "crosscheck/packing_model.hpp"
#include "crosscheck/two_disc_model.hpp"

using namespace gsr;
using namespace gsr::crosscheck;
using gsr::dem::test::LawCase;

namespace {

const std::vector<LawCase>& cases() {
  static const std::vector<LawCase> c = dem::test::load_contact_law_cases();
  return c;
}

bool packing_case(const LawCase& c) {
  const dem::test::CaseExpected& e = c.expected;
  // The model refuses a contact at an event at t = 0, i.e. whose stored spring is not
  // clearly inside the cap; the table's advanced spring must stick as well.
  return c.rectangle_spring() && c.params.tangential_law == 0 && c.params.clip_normal &&
         c.params.coulomb == dem::CoulombNormal::total && c.touching && e.touching &&
         e.f_n > 0.0 && !e.sliding && c.params.k_t * std::fabs(c.xi) < (1.0 - 1e-6) * e.f_t_cap &&
         std::fabs(e.f_t_trial) < (1.0 - 1e-6) * e.f_t_cap;
}

bool two_disc_case(const LawCase& c) {
  return c.rectangle_spring() && c.params.tangential_law == 0 && c.params.clip_normal &&
         c.params.coulomb == dem::CoulombNormal::total && c.expected.touching && !c.any_fixed() && c.shift == 0.0 && (c.damping_kind != "c" || c.damping_value == 0.0);
}

// The case as an engine snapshot: two discs, one touching pair; velocities as the Gear
// scaled derivatives v h with h = 2^-10, so that the model's v = x[1] / h is exact.
dem::EngineSnapshot snapshot_of(const LawCase& c) {
  dem::EngineSnapshot s;
  s.dt = 0x1.0p-10;
  for (int k = 0; k < 4; ++k) {
    s.x[k].assign(2, 0.0);
    s.y[k].assign(2, 0.0);
    s.theta[k].assign(2, 0.0);
  }
  for (int d = 0; d < 2; ++d) {
    const dem::test::CaseDisc& q = c.disc[d];
    s.radius.push_back(q.R);
    s.fixed.push_back(q.fixed ? 1 : 0);
    s.x[0][d] = q.x;
    s.y[0][d] = q.y;
    s.x[1][d] = q.vx * s.dt;
    s.y[1][d] = q.vy * s.dt;
    s.theta[1][d] = q.w * s.dt;
  }
  dem::ContactRecord r;
  r.i = 0;
  r.j = 1;
  r.shift = c.shift;
  r.damping = c.pair_damping();
  r.xi = c.xi;
  r.touching = 1;
  s.pairs.push_back(r);
  return s;
}

}  // namespace

TEST_CASE("The packing model's contact forces reproduce the sticking cases of the contact-law table") {
  dem::test::worst_law_error() = 0.0;
  std::size_t run = 0, periodic = 0, fixed = 0, radius_lever = 0;
  for (const LawCase& c : cases()) {
    if (!packing_case(c)) continue;
    CAPTURE(c.name);
    ++run;
    periodic += c.shift != 0.0;
    fixed += c.any_fixed();
    radius_lever += !c.midpoint_lever();
    dem::EngineParams params;
    params.contact = c.params;
    params.density = c.density;
    params.gravity = 0.0;
    params.dt = 0x1.0p-10;
    const dem::EngineSnapshot snap = snapshot_of(c);
    PackingLoad load;
    load.disc = c.disc[1].fixed ? 0 : 1;
    load.ramp_time = 1.0;  // the load is 0 at t = 0
    PackingModel model(snap, params, load);
    model.set_spring_lead(c.dt_inc);
    const std::vector<double> y = model.initial_state();
    const PackingModel::Forces f = model.contact_forces(y.data());
    const dem::test::CaseExpected& e = c.expected;
    CHECK_LAW_VALUE("f_n", f.f_n[0], e.f_n, e.force_scale);
    CHECK_LAW_VALUE("f_t", f.f_t[0], e.f_t, e.force_scale);
    CHECK_LAW_VALUE("spring", f.spring[0], e.xi, e.spring_scale);
    CHECK_LAW_VALUE("fx on j", f.fx[1], e.fx, e.force_scale);
    CHECK_LAW_VALUE("fy on j", f.fy[1], e.fy, e.force_scale);
    CHECK(f.fx[0] == -f.fx[1]);
    CHECK(f.fy[0] == -f.fy[1]);
    CHECK_LAW_VALUE("torque on i", f.torque[0], e.torque_i, e.torque_scale);
    CHECK_LAW_VALUE("torque on j", f.torque[1], e.torque_j, e.torque_scale);

    // The right-hand side: accelerations times mass and inertia are these forces, and
    // the spring's rate is v_t.
    std::vector<double> dydt(model.state_size());
    model.rhs(0.0, y.data(), dydt.data());
    for (std::size_t k = 0; k < model.mobile().size(); ++k) {
      const std::uint32_t d = model.mobile()[k];
      const double m = model.mass(d), r = c.disc[d].R;
      const double sign = d == 1 ? 1.0 : -1.0;  // force on i is minus that on j
      CAPTURE(d);
      CHECK_LAW_VALUE("m ax", m * dydt[6 * k + 3], sign * e.fx, e.force_scale);
      CHECK_LAW_VALUE("m ay", m * dydt[6 * k + 4], sign * e.fy, e.force_scale);
      CHECK_LAW_VALUE("I alpha", 0.5 * m * r * r * dydt[6 * k + 5], d == 1 ? e.torque_j : e.torque_i,
                      e.torque_scale);
    }
    CHECK_LAW_VALUE("dxi/dt dt_inc", dydt[model.xi_index(0)] * c.dt_inc, e.xi_advanced - c.xi, e.spring_scale);
  }
  MESSAGE(run << " cases; largest difference from the table: " << dem::test::worst_law_error()
              << " of the scale");
  CHECK(run >= 6);
  CHECK(periodic >= 1);
  CHECK(fixed >= 1);
  CHECK(radius_lever >= 1);
}

TEST_CASE("The two-disc model reproduces the free-pair cases of the contact-law table in every regime") {
  dem::test::worst_law_error() = 0.0;
  std::size_t run = 0, slip = 0, clipped = 0;
  for (const LawCase& c : cases()) {
    if (!two_disc_case(c)) continue;
    CAPTURE(c.name);
    ++run;
    TwoDiscSetup setup;
    setup.contact = c.params;
    setup.density = c.density;
    for (int d = 0; d < 2; ++d) {
      const dem::test::CaseDisc& q = c.disc[d];
      setup.radius[d] = q.R;
      setup.disc[d] = {q.x, q.y, 0.0, q.vx, q.vy, q.w};
    }
    const TwoDiscModel model(setup);
    const dem::test::CaseExpected& e = c.expected;
    CHECK_LAW_VALUE("c", model.damping(), e.c, e.c);

    std::array<double, kStateSize> y = model.initial_state();
    const PairKinematics k = model.kinematics(y.data());
    CHECK_LAW_VALUE("delta", k.delta, e.delta, e.spring_scale);
    CHECK_LAW_VALUE("v_n", k.vn * e.c, e.v_n * e.c, e.force_scale);
    CHECK_LAW_VALUE("v_t dt_inc", k.vt * c.dt_inc, e.v_t * c.dt_inc, e.spring_scale);
    // The spring the engine evaluates the force with: advanced by v_t dt_inc.
    y[kXi] = c.xi + k.vt * c.dt_inc;

    // The table's regime, and the model's events agree with it: inside the cap (stick
    // events > 0), beyond it on the side of the spring, or the normal force at <= 0.
    Mode mode{Regime::stick, 0};
    if (e.clipped) {
      mode = {Regime::clipped, 0};
      clipped += 1;
    } else if (e.sliding) {
      mode = {Regime::slip, e.xi_advanced > 0.0 ? 1 : -1};
      slip += 1;
    }
    std::array<double, TwoDiscModel::kEvents> g{};
    model.events({Regime::stick, 0}, y.data(), g.data());
    if (mode.regime == Regime::clipped) CHECK(g[1] <= 0.0);
    if (mode.regime == Regime::slip) CHECK(g[mode.slip_sign > 0 ? 2 : 3] < 0.0);
    if (mode.regime == Regime::stick) CHECK((g[1] > 0.0 && g[2] > 0.0 && g[3] > 0.0));

    double f_n = 0.0, f_t = 0.0;
    model.contact_force(mode, y.data(), f_n, f_t);
    CHECK_LAW_VALUE("f_n", f_n, e.f_n, e.force_scale);
    CHECK_LAW_VALUE("f_t", f_t, e.f_t, e.force_scale);
    CHECK_LAW_VALUE("spring", model.spring(mode, y.data()), e.xi, e.spring_scale);

    // Forces and torques from the right-hand side (accelerations times mass, inertia).
    std::array<double, kStateSize> dydt{};
    model.rhs(mode, y.data(), dydt.data());
    CHECK_LAW_VALUE("m_j ax", model.mass(1) * dydt[state_index(1, 3)], e.fx, e.force_scale);
    CHECK_LAW_VALUE("m_j ay", model.mass(1) * dydt[state_index(1, 4)], e.fy, e.force_scale);
    CHECK_LAW_VALUE("m_i ax", model.mass(0) * dydt[state_index(0, 3)], -e.fx, e.force_scale);
    CHECK_LAW_VALUE("m_i ay", model.mass(0) * dydt[state_index(0, 4)], -e.fy, e.force_scale);
    CHECK_LAW_VALUE("I_i alpha", model.inertia(0) * dydt[state_index(0, 5)], e.torque_i, e.torque_scale);
    CHECK_LAW_VALUE("I_j alpha", model.inertia(1) * dydt[state_index(1, 5)], e.torque_j, e.torque_scale);
  }
  MESSAGE(run << " cases; largest difference from the table: " << dem::test::worst_law_error()
              << " of the scale");
  CHECK(run >= 8);
  CHECK(slip >= 2);
  CHECK(clipped >= 1);
}
