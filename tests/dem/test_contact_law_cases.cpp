// The table of contact-law cases (tests/data/contact_law_cases.yaml, expected values from
// the stated physics) against evaluate_contact and the contact loop: one pair per list
// (the loop's scalar tail), and all cases of one law in one list on distinct discs (the
// loop takes one law per call; the largest list runs the two-lane path with an odd count,
// the last pair in the scalar tail), once more behind an extra pair so that every case
// changes lane. Tolerance: 1e-12 of each result's scale (why: contact_law_cases.hpp).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "contact_law_cases.hpp"
#include "dem/contact_law.hpp"

using namespace gsr::dem;
using gsr::dem::test::LawCase;

namespace {

const std::vector<LawCase>& cases() {
  static const std::vector<LawCase> c = test::load_contact_law_cases();
  return c;
}

ContactRecord record_of(const LawCase& c, std::uint32_t i) {
  ContactRecord r;
  r.i = i;
  r.j = i + 1;
  r.shift = c.shift;
  r.damping = c.pair_damping();
  r.xi = c.xi;
  r.vt_previous = c.vt_previous;
  r.touching = c.touching ? 1 : 0;
  return r;
}

// Discs and pairs for the contact loop: each case on its own two discs.
struct PairList {
  std::vector<double> x, y, vx, vy, w, r, fx, fy, tq;
  std::vector<ContactRecord> pairs;
  void add_discs(const LawCase& c) {
    for (const test::CaseDisc& d : c.disc) {
      x.push_back(d.x);
      y.push_back(d.y);
      vx.push_back(d.vx);
      vy.push_back(d.vy);
      w.push_back(d.w);
      r.push_back(d.R);
    }
  }
  void add(const LawCase& c) {
    pairs.push_back(record_of(c, static_cast<std::uint32_t>(x.size())));
    add_discs(c);
  }
  ContactEvents run(const ContactCoefficients& p, double dt_inc) {
    fx.assign(x.size(), 0.0);
    fy.assign(x.size(), 0.0);
    tq.assign(x.size(), 0.0);
    const ContactArrays a{x.data(), y.data(), vx.data(), vy.data(), w.data(),
                          r.data(), fx.data(), fy.data(), tq.data()};
    ContactEvents ev;
    accumulate_contact_forces(p, pairs, a, dt_inc, ev);
    return ev;
  }
};

// The scale of v_t: spring_scale holds |v_rel| dt_inc (an apart pair's v_t(t) is exact).
double vt_scale(const LawCase& c) {
  return c.expected.touching ? c.expected.spring_scale / c.dt_inc : 0.0;
}

// The loop's outcome for the case whose pair is pairs[k] on discs (i, i + 1).
void check_loop_result(const LawCase& c, const PairList& l, std::size_t k) {
  const test::CaseExpected& e = c.expected;
  const ContactRecord& rec = l.pairs[k];
  const std::size_t i = rec.i, j = rec.j;
  CHECK(bool(rec.touching) == e.touching);
  CHECK(bool(rec.sliding) == e.sliding);
  CHECK_LAW_VALUE("xi", rec.xi, e.xi, e.spring_scale);
  CHECK_LAW_VALUE("v_t(t) kept", rec.vt_previous, e.vt_previous, vt_scale(c));
  CHECK_LAW_VALUE("fx on j", l.fx[j], e.fx, e.force_scale);
  CHECK_LAW_VALUE("fy on j", l.fy[j], e.fy, e.force_scale);
  CHECK(l.fx[i] == -l.fx[j]);  // Newton's third law, exactly
  CHECK(l.fy[i] == -l.fy[j]);
  CHECK_LAW_VALUE("torque on i", l.tq[i], e.torque_i, e.torque_scale);
  CHECK_LAW_VALUE("torque on j", l.tq[j], e.torque_j, e.torque_scale);
}

// The loop's contact events expected for a set of cases.
ContactEvents expected_events(const std::vector<const LawCase*>& set) {
  ContactEvents ev;
  for (const LawCase* c : set) {
    ev.made += !c->touching && c->expected.touching;
    ev.broken += c->touching && !c->expected.touching;
    ev.touching += c->expected.touching;
    ev.sliding += c->expected.sliding;
  }
  return ev;
}

void check_events(const ContactEvents& got, const ContactEvents& want) {
  CHECK(got.made == want.made);
  CHECK(got.broken == want.broken);
  CHECK(got.touching == want.touching);
  CHECK(got.sliding == want.sliding);
}

// The cases grouped by the law's switches and dt_inc: one list per group, as the loop
// takes one law and one dt_inc per call.
std::vector<std::vector<const LawCase*>> groups() {
  std::vector<std::vector<const LawCase*>> g;
  auto same_law = [](const LawCase& a, const LawCase& b) {
    const ContactCoefficients &p = a.params, &q = b.params;
    return p.k_n == q.k_n && p.k_t == q.k_t && p.mu == q.mu && p.clip_normal == q.clip_normal &&
           p.coulomb == q.coulomb && p.lever == q.lever && p.tangential_spring == q.tangential_spring &&
           p.normal_law == q.normal_law && p.tangential_law == q.tangential_law &&
           a.dt_inc == b.dt_inc;
  };
  for (const LawCase& c : cases()) {
    bool placed = false;
    for (auto& group : g)
      if (same_law(*group.front(), c)) {
        group.push_back(&c);
        placed = true;
        break;
      }
    if (!placed) g.push_back({&c});
  }
  return g;
}

}  // namespace

TEST_CASE("The contact-law table covers what it should") {
  const std::vector<LawCase>& all = cases();
  REQUIRE(all.size() >= 12);
  std::size_t sliding = 0, clipped = 0, radius_lever = 0, periodic = 0, fixed = 0, at_rest = 0;
  std::size_t trapezoid = 0, trapezoid_new = 0, trapezoid_sliding = 0, trapezoid_apart = 0;
  for (const LawCase& c : all) {
    if (!c.rectangle_spring()) {
      ++trapezoid;
      trapezoid_new += !c.touching && c.expected.touching && c.vt_previous != 0.0;
      trapezoid_sliding += c.expected.sliding;
      trapezoid_apart += !c.expected.touching;
    }
    sliding += c.expected.sliding;
    clipped += c.expected.clipped;
    radius_lever += !c.midpoint_lever();
    periodic += c.shift != 0.0;
    fixed += c.any_fixed();
    at_rest += c.at_rest() && c.midpoint_lever() && c.expected.touching;
  }
  CHECK(sliding >= 3);
  CHECK(clipped >= 1);
  CHECK(radius_lever >= 2);
  CHECK(periodic >= 1);
  CHECK(fixed >= 2);
  CHECK(at_rest >= 4);
  CHECK(trapezoid >= 4);
  CHECK(trapezoid_new >= 1);  // a new contact ignores the record's v_t(t)
  CHECK(trapezoid_sliding >= 1);
  CHECK(trapezoid_apart >= 1);
  // The pair's damping coefficient: the library's rule against the script's.
  for (const LawCase& c : all) {
    if (!c.expected.touching) continue;
    CAPTURE(c.name);
    CHECK(c.pair_damping() == doctest::Approx(c.expected.c).epsilon(1e-14));
  }
}

TEST_CASE("evaluate_contact reproduces every case of the table") {
  test::worst_law_error() = 0.0;
  for (const LawCase& c : cases()) {
    if (!c.expected.touching) continue;  // evaluate_contact is the law of a touching pair
    CAPTURE(c.name);
    const test::CaseDisc &a = c.disc[0], &b = c.disc[1];
    // The geometry as the contact loop forms it.
    const double dx = b.x - a.x + c.shift, dy = b.y - a.y;
    const double d = std::sqrt(dx * dx + dy * dy), inv_d = 1.0 / d;
    ContactRecord rec = record_of(c, 0);
    const ContactForce f = evaluate_contact(c.params, dx * inv_d, dy * inv_d, a.R + b.R - d, a.R, b.R,
                                            b.vx - a.vx, b.vy - a.vy, a.w, b.w, c.dt_inc, rec);
    const test::CaseExpected& e = c.expected;
    CHECK_LAW_VALUE("delta", a.R + b.R - d, e.delta, e.spring_scale);
    CHECK_LAW_VALUE("fx", f.fx, e.fx, e.force_scale);
    CHECK_LAW_VALUE("fy", f.fy, e.fy, e.force_scale);
    CHECK_LAW_VALUE("f_n", f.f_n, e.f_n, e.force_scale);
    CHECK_LAW_VALUE("f_t", f.f_t, e.f_t, e.force_scale);
    CHECK_LAW_VALUE("torque_i", f.torque_i, e.torque_i, e.torque_scale);
    CHECK_LAW_VALUE("torque_j", f.torque_j, e.torque_j, e.torque_scale);
    CHECK_LAW_VALUE("xi", rec.xi, e.xi, e.spring_scale);
    CHECK_LAW_VALUE("v_t(t) kept", rec.vt_previous, e.vt_previous, vt_scale(c));
    CHECK(bool(rec.sliding) == e.sliding);
  }
  MESSAGE("largest difference from the table: " << test::worst_law_error() << " of the scale");
}

TEST_CASE("The contact loop reproduces every case of the table, one pair per list") {
  test::worst_law_error() = 0.0;
  for (const LawCase& c : cases()) {
    CAPTURE(c.name);
    PairList l;
    l.add(c);
    const ContactEvents ev = l.run(c.params, c.dt_inc);
    check_loop_result(c, l, 0);
    check_events(ev, expected_events({&c}));
  }
  MESSAGE("largest difference from the table: " << test::worst_law_error() << " of the scale");
}

TEST_CASE("The contact loop reproduces the table with all cases of one law in one list") {
  // Groups of one law; the largest ones take the two-lane path. With a leading pair of
  // discs far apart, every case of a group moves to the other lane (or the tail).
  test::worst_law_error() = 0.0;
  std::size_t pairs_in_lists = 0;
  for (const auto& group : groups()) {
    for (bool leading_pair : {false, true}) {
      PairList l;
      if (leading_pair) {
        LawCase apart = *group.front();
        apart.disc[0] = {-50.0, -50.0, 0.0, 0.0, 0.0, 0.5, false};
        apart.disc[1] = {50.0, -50.0, 0.0, 0.0, 0.0, 0.5, false};
        apart.shift = 0.0;
        apart.touching = false;
        l.add(apart);
      }
      for (const LawCase* c : group) l.add(*c);
      const ContactEvents ev = l.run(group.front()->params, group.front()->dt_inc);
      const std::size_t first = leading_pair ? 1 : 0;
      for (std::size_t k = 0; k < group.size(); ++k) {
        CAPTURE(group[k]->name);
        CAPTURE(leading_pair);
        check_loop_result(*group[k], l, first + k);
      }
      check_events(ev, expected_events(group));
      pairs_in_lists = std::max(pairs_in_lists, l.pairs.size());
    }
  }
  MESSAGE("largest difference from the table: " << test::worst_law_error() << " of the scale");
  CHECK(pairs_in_lists >= 5);  // at least one list runs two lanes and the scalar tail
}
