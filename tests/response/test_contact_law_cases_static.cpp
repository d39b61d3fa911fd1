// The contact-law table (tests/data/contact_law_cases.yaml) against the static network's
// forces: the cases the static law covers (at rest, touching, either lever arm), each
// as a network of one contact, with the natural regime and with every frozen regime.
// At rest the spring does not advance (v_t = 0) and the dashpot is idle, so the table's
// force, torques and overlap are the static ones.
// Tolerance: 1e-12 of each result's scale (why: contact_law_cases.hpp).
#include <doctest/doctest.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "contact_law_cases.hpp"
#include "response/static_network.hpp"

using namespace gsr;
using gsr::dem::test::LawCase;

namespace {

bool static_case(const LawCase& c) {
  return c.at_rest() && c.rectangle_spring() && c.expected.touching;
}

// The case as an engine snapshot at rest: two discs, one touching pair, no gravity.
dem::EngineSnapshot snapshot_of(const LawCase& c) {
  dem::EngineSnapshot s;
  s.dt = 1e-3;
  for (const dem::test::CaseDisc& d : c.disc) {
    s.radius.push_back(d.R);
    s.fixed.push_back(d.fixed ? 1 : 0);
  }
  for (int k = 0; k < 4; ++k) {
    s.x[k].assign(2, 0.0);
    s.y[k].assign(2, 0.0);
    s.theta[k].assign(2, 0.0);
  }
  s.x[0] = {c.disc[0].x, c.disc[1].x};
  s.y[0] = {c.disc[0].y, c.disc[1].y};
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

dem::EngineParams params_of(const LawCase& c) {
  dem::EngineParams p;
  p.contact = c.params;
  p.density = c.density;
  p.gravity = 0.0;
  p.dt = 1e-3;
  return p;
}

// The static forces of the one contact against a row of the table.
void check_static_forces(const LawCase& c, const response::StaticForces& f, double f_t, double fx, double fy,
                         double torque_i, double torque_j) {
  const dem::test::CaseExpected& e = c.expected;
  CHECK_LAW_VALUE("f_n", f.f_n[0], e.f_n, e.force_scale);
  CHECK_LAW_VALUE("f_t", f.f_t[0], f_t, e.force_scale);
  CHECK_LAW_VALUE("overlap", f.overlap[0], e.delta, e.spring_scale);
  CHECK_LAW_VALUE("fx on j", f.fx[1], fx, e.force_scale);
  CHECK_LAW_VALUE("fy on j", f.fy[1], fy, e.force_scale);
  CHECK(f.fx[0] == -f.fx[1]);  // Newton's third law, exactly
  CHECK(f.fy[0] == -f.fy[1]);
  CHECK_LAW_VALUE("torque on i", f.torque[0], torque_i, e.torque_scale);
  CHECK_LAW_VALUE("torque on j", f.torque[1], torque_j, e.torque_scale);
}

}  // namespace

TEST_CASE("The static network reproduces the at-rest cases of the contact-law table") {
  const std::vector<LawCase> all = dem::test::load_contact_law_cases();
  dem::test::worst_law_error() = 0.0;
  std::size_t run = 0, sliding = 0, fixed = 0;
  for (const LawCase& c : all) {
    if (!static_case(c)) continue;
    CAPTURE(c.name);
    ++run;
    sliding += c.expected.sliding;
    fixed += c.any_fixed();
    const dem::EngineSnapshot snap = snapshot_of(c);
    const response::StaticNetwork net(snap, params_of(c));
    REQUIRE(net.contacts().size() == 1);
    response::StaticState s = net.state();
    const std::vector<double> zero(2, 0.0);
    const dem::test::CaseExpected& e = c.expected;

    // Natural regime (the Coulomb cap decides): the table's outcome.
    check_static_forces(c, net.forces(s, zero, zero), e.f_t, e.fx, e.fy, e.torque_i, e.torque_j);
    // The regime: sliding against the spring (f_t = -sign(xi) mu N), else sticking.
    const std::int8_t regime = e.sliding ? (e.xi_advanced > 0.0 ? -1 : 1) : 0;
    CHECK(net.regimes(s) == std::vector<std::int8_t>{regime});

    // Frozen regimes: sticking keeps the full spring force, sliding holds f_t at +-mu N
    // whatever the spring.
    REQUIRE(e.has_frozen);
    const std::pair<std::int8_t, const dem::test::CaseExpected::Frozen*> frozen[] = {
        {0, &e.stick}, {1, &e.slide_plus}, {-1, &e.slide_minus}};
    for (const auto& [slip, row] : frozen) {
      const int frozen_regime = slip;
      CAPTURE(frozen_regime);
      s.slip = {slip};
      check_static_forces(c, net.forces(s, zero, zero), row->f_t, row->fx, row->fy, row->torque_i, row->torque_j);
    }
  }
  MESSAGE(run << " cases; largest difference from the table: " << dem::test::worst_law_error()
              << " of the scale");
  CHECK(run >= 4);
  CHECK(sliding >= 2);
  CHECK(fixed >= 1);
}
