// Every elastic normal law of dem::NormalLaws (contact_law_parts.hpp) against its own
// definition: the stiffness and the energy each evaluator takes from the law agree with
// the force (central differences), the dashpot keeps the damping ratio and its slope is
// its derivative, the force vanishes at zero overlap, two pairs in one SSE2 register give
// each pair's scalar bits, and the run-time dispatch reaches each law.
// A law added to the list is tested here without a line of its own.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <set>
#include <string>

#include "core/error.hpp"
#include "dem/contact_law.hpp"

using namespace gsr::dem;

namespace {

template <class Law>
void check_law() {
  CAPTURE(std::string(Law::name));
  const double k_n = 2.5e4;
  const double radii[][2] = {{0.5, 0.5}, {0.5, 0.9}, {1.0, 0.6}};
  CHECK(Law::force(k_n, 0.0, 0.5, 0.5) == 0.0);
  CHECK(Law::energy(k_n, 0.0, 0.5, 0.5) == 0.0);
  for (const auto& r : radii) {
    // Overlaps of a packing at rest (delta / R ~ 1e-3) and of a hard collision; a small
    // tension, which the static network's fixed contacts may reach.
    for (double delta : {-2e-4, 1e-5, 1e-3, 2e-2, 0.1}) {
      CAPTURE(delta);
      const double h = 1e-5 * std::fabs(delta);
      const double f = Law::force(k_n, delta, r[0], r[1]);
      const double df = (Law::force(k_n, delta + h, r[0], r[1]) - Law::force(k_n, delta - h, r[0], r[1])) / (2 * h);
      const double de = (Law::energy(k_n, delta + h, r[0], r[1]) - Law::energy(k_n, delta - h, r[0], r[1])) / (2 * h);
      CHECK(Law::stiffness(k_n, delta, r[0], r[1]) == doctest::Approx(df).epsilon(1e-7));
      CHECK(de == doctest::Approx(f).epsilon(1e-7));
      CHECK(std::isfinite(f));
      if (delta > 0) {
        CHECK(f > 0.0);  // a touching contact pushes
        CHECK(Law::stiffness(k_n, delta, r[0], r[1]) > 0.0);
      }
      // The dashpot keeps the pair's damping ratio: c sqrt(stiffness / k_n); its slope.
      const double c = 3.0;
      const double dashpot = Law::dashpot(c, delta, r[0], r[1]);
      CHECK(dashpot == doctest::Approx(c * std::sqrt(Law::stiffness(k_n, delta, r[0], r[1]) / k_n)).epsilon(1e-12));
      const double dc = (Law::dashpot(c, delta + h, r[0], r[1]) - Law::dashpot(c, delta - h, r[0], r[1])) / (2 * h);
      CHECK(Law::dashpot_slope(c, delta, r[0], r[1]) == doctest::Approx(dc).epsilon(1e-7).scale(1e-9 * c));
      // Two pairs at once: each lane the scalar bits.
      const Pack fp = Law::force(k_n, Pack{delta, 0.5 * delta}, Pack{r[0], r[1]}, Pack{r[1], r[0]});
      const double f2 = Law::force(k_n, 0.5 * delta, r[1], r[0]);
      const double fp0 = fp[0], fp1 = fp[1];  // a vector element has no address (clang)
      CHECK(std::memcmp(&fp0, &f, sizeof f) == 0);
      CHECK(std::memcmp(&fp1, &f2, sizeof f2) == 0);
      const Pack cp = Law::dashpot(Pack{c, c}, Pack{delta, 0.5 * delta}, Pack{r[0], r[1]}, Pack{r[1], r[0]});
      const double c2 = Law::dashpot(c, 0.5 * delta, r[1], r[0]);
      const double cp0 = cp[0], cp1 = cp[1];
      CHECK(std::memcmp(&cp0, &dashpot, sizeof dashpot) == 0);
      CHECK(std::memcmp(&cp1, &c2, sizeof c2) == 0);
    }
  }
  // The run-time dispatch reaches this law.
  const auto index = normal_law_index(Law::name);
  REQUIRE(index.has_value());
  ContactCoefficients p;
  p.k_n = k_n;
  p.normal_law = *index;
  CHECK(elastic_normal_force(p, 3e-3, 0.5, 0.7) == Law::force(k_n, 3e-3, 0.5, 0.7));
  CHECK(normal_stiffness(p, 3e-3, 0.5, 0.7) == Law::stiffness(k_n, 3e-3, 0.5, 0.7));
  CHECK(elastic_energy(p, 3e-3, 0.5, 0.7) == Law::energy(k_n, 3e-3, 0.5, 0.7));
  CHECK(normal_dashpot(p, 2.0, 3e-3, 0.5, 0.7) == Law::dashpot(2.0, 3e-3, 0.5, 0.7));
  CHECK(normal_dashpot_slope(p, 2.0, 3e-3, 0.5, 0.7) == Law::dashpot_slope(2.0, 3e-3, 0.5, 0.7));
}

template <class... Laws>
void check_all(LawList<Laws...>) {
  (check_law<Laws>(), ...);
}

}  // namespace

TEST_CASE("every normal law: stiffness, energy and dashpot agree with its force, packed bits are scalar bits") {
  check_all(NormalLaws{});
}

TEST_CASE("the normal laws: the linear spring first, names unique, an index past the list refused") {
  REQUIRE(NormalLaws::size >= 1);
  CHECK(normal_law_name(0) == "linear");  // index 0 is absent from artifacts: the default
  std::set<std::string> names;
  for (std::uint8_t k = 0; k < NormalLaws::size; ++k) names.insert(std::string(normal_law_name(k)));
  CHECK(names.size() == NormalLaws::size);
  CHECK(normal_law_name(NormalLaws::size).empty());
  CHECK(!normal_law_index("hookean").has_value());
  ContactCoefficients p;
  p.k_n = 1.0;
  p.normal_law = NormalLaws::size;
  try {
    p.validate();
    FAIL("an unknown normal law was accepted");
  } catch (const gsr::Error& e) {
    CHECK(e.context().key == "contact.normal_law");
    CHECK(std::string(e.what()).find("invalid") != std::string::npos);
  }
}

namespace {

// A tangential stiffness law of dem::TangentialLaws against its own definition: the slope is
// the stiffness's derivative, a constant law is constant, two pairs in one register give
// each pair's scalar bits, and the run-time dispatch reaches the law.
template <class Law>
void check_tangential_law() {
  CAPTURE(std::string(Law::name));
  const double k_t = 1.25e4;
  const double radii[][2] = {{0.5, 0.5}, {0.5, 0.9}, {1.0, 0.6}};
  for (const auto& r : radii)
    for (double delta : {-2e-4, 1e-5, 1e-3, 2e-2, 0.1}) {
      CAPTURE(delta);
      const double h = 1e-5 * std::fabs(delta);
      const double k = Law::stiffness(k_t, delta, r[0], r[1]);
      const double dk = (Law::stiffness(k_t, delta + h, r[0], r[1]) - Law::stiffness(k_t, delta - h, r[0], r[1])) / (2 * h);
      CHECK(std::isfinite(k));
      CHECK(k >= 0.0);
      CHECK(Law::stiffness_slope(k_t, delta, r[0], r[1]) == doctest::Approx(dk).epsilon(1e-7).scale(1e-9 * k_t));
      if (Law::constant) CHECK(k == k_t);
      const Pack kp = Law::stiffness(k_t, Pack{delta, 0.5 * delta}, Pack{r[0], r[1]}, Pack{r[1], r[0]});
      const double k2 = Law::stiffness(k_t, 0.5 * delta, r[1], r[0]);
      const double kp0 = kp[0], kp1 = kp[1];
      CHECK(std::memcmp(&kp0, &k, sizeof k) == 0);
      CHECK(std::memcmp(&kp1, &k2, sizeof k2) == 0);
    }
  const auto index = part_index(TangentialLaws{}, Law::name);
  REQUIRE(index.has_value());
  ContactCoefficients p;
  p.k_t = k_t;
  p.tangential_law = *index;
  CHECK(tangential_stiffness(p, 3e-3, 0.5, 0.7) == Law::stiffness(k_t, 3e-3, 0.5, 0.7));
  CHECK(tangential_stiffness_slope(p, 3e-3, 0.5, 0.7) == Law::stiffness_slope(k_t, 3e-3, 0.5, 0.7));
}

template <class... Laws>
void check_all_tangential(LawList<Laws...>) {
  (check_tangential_law<Laws>(), ...);
}

}  // namespace

TEST_CASE("every tangential stiffness law: the slope is the stiffness's derivative, packed bits are scalar bits") {
  REQUIRE(part_name(TangentialLaws{}, 0) == "linear");  // index 0 is absent from artifacts: the default
  check_all_tangential(TangentialLaws{});
}
