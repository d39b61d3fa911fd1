// The five equilibrium tests on crafted states: each one fails when, and only when, its
// own condition is violated.
#include <doctest/doctest.h>

#include "equilibrium/criteria.hpp"

using namespace gsr::equilibrium;

namespace {

// A state in which all five tests hold.
EquilibriumSample resting() {
  EquilibriumSample s;
  s.contacts_made = s.contacts_broken = 0;
  s.sliding = 0;
  s.load_x = 0.0;
  s.load_y = -100.0;
  s.bottom_force_x = 1e-4;
  s.bottom_force_y = -100.0 + 2e-3;  // relative error 2e-5
  s.grains = 50;
  s.grains_below_min = 0;
  s.min_contacts = 2;
  s.kinetic_energy_per_grain = 1e-12;
  return s;
}

const Thresholds kT{.weight_tolerance = 1e-4, .min_contacts = 2, .kinetic_energy_per_grain = 1e-10};

}  // namespace

TEST_CASE("equilibrium: a resting state passes all five tests") {
  const auto r = evaluate(resting(), kT);
  CHECK(all_hold(r));
  CHECK(summary(r) == "all five tests hold");
}

TEST_CASE("equilibrium: each test fails on its own violation only") {
  SUBCASE("(1) a contact made") {
    auto s = resting();
    s.contacts_made = 1;
    const auto r = evaluate(s, kT);
    CHECK_FALSE(r[0].holds);
    CHECK(r[1].holds);
    CHECK(r[2].holds);
    CHECK(r[3].holds);
    CHECK(r[4].holds);
    CHECK(summary(r).find("(1) 1 contacts made, 0 broken") != std::string::npos);
  }
  SUBCASE("(1) a contact broken") {
    auto s = resting();
    s.contacts_broken = 2;
    CHECK_FALSE(no_contact_changes(s).holds);
  }
  SUBCASE("(2) one sliding contact") {
    auto s = resting();
    s.sliding = 1;
    const auto r = evaluate(s, kT);
    CHECK_FALSE(r[1].holds);
    CHECK(r[0].holds);
    CHECK(r[2].holds);
  }
  SUBCASE("(3) bottom force off by more than the tolerance, vertically or sideways") {
    auto s = resting();
    s.bottom_force_y = -100.0 * (1.0 - 2e-4);
    CHECK_FALSE(bottom_carries_load(s, kT).holds);
    auto t = resting();
    t.bottom_force_x = 0.02;  // 2e-4 of the load, sideways
    CHECK_FALSE(bottom_carries_load(t, kT).holds);
    auto u = resting();
    u.bottom_force_y = -100.0 * (1.0 - 0.9e-4);
    CHECK(bottom_carries_load(u, kT).holds);
  }
  SUBCASE("(3) an external load must be carried too") {
    auto s = resting();
    s.load_x = 3.0;  // e.g. an overload at 45 degrees
    s.load_y = -103.0;
    CHECK_FALSE(bottom_carries_load(s, kT).holds);
    s.bottom_force_x = 3.0;
    s.bottom_force_y = -103.0;
    CHECK(bottom_carries_load(s, kT).holds);
  }
  SUBCASE("(4) one grain with a single contact") {
    auto s = resting();
    s.grains_below_min = 1;
    s.min_contacts = 1;
    const auto r = evaluate(s, kT);
    CHECK_FALSE(r[3].holds);
    CHECK(r[3].detail.find("1 grains with fewer than 2 contacts") != std::string::npos);
  }
  SUBCASE("(5) kinetic energy at the threshold is not below it") {
    auto s = resting();
    s.kinetic_energy_per_grain = kT.kinetic_energy_per_grain;
    CHECK_FALSE(at_rest(s, kT).holds);
    s.kinetic_energy_per_grain = 0.99 * kT.kinetic_energy_per_grain;
    CHECK(at_rest(s, kT).holds);
  }
  SUBCASE("a state with no grains is not an equilibrium") {
    auto s = resting();
    s.grains = 0;
    CHECK_FALSE(enough_contacts(s, kT).holds);
  }
}

TEST_CASE("equilibrium: the summary names every failing test with its numbers") {
  auto s = resting();
  s.sliding = 3;
  s.kinetic_energy_per_grain = 5e-9;
  const std::string text = summary(evaluate(s, kT));
  CHECK(text.find("failing: (2) 3 sliding contacts") == 0);
  CHECK(text.find("(5) kinetic energy per grain 5e-09 (threshold 1e-10)") != std::string::npos);
  CHECK(text.find("(1)") == std::string::npos);
}
