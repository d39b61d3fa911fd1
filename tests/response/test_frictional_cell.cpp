// The periodic cell compressed with friction: it reaches its pressure in a static state
// (forces and torques within the tolerance, every spring inside its Coulomb cone after the
// unloading), jams less coordinated than the same discs without friction, and its network
// is measured with the springs it made.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

#include "response/frictional_cell.hpp"
#include "response/periodic_cell.hpp"
#include "cell_radii.hpp"

using namespace gsr;

namespace {

dem::EngineParams frictional_model(double mu) {
  dem::EngineParams m;
  m.gravity = 0.0;
  m.contact.k_n = 1000.0;
  m.contact.k_t = 500.0;
  m.contact.mu = mu;
  m.dt = 1e-3;
  return m;
}

double contacts_per_disc(const response::PeriodicCell& c) { return 2.0 * double(c.springs.size()) / double(c.radius.size()); }

}  // namespace

TEST_CASE("frictional cell: the pressure is reached in a static state inside the Coulomb cones, the same bits again") {
  const dem::EngineParams m = frictional_model(0.5);
  const std::vector<double> r = test::cell_radii(300, 5);
  const double p = 0.5;  // overlaps of about p / k_n = 5e-4 of a diameter
  const response::FrictionalCompressionOptions o{.pressure = p};
  const response::PeriodicCell a = response::compress_frictional_cell(r, m.contact, o, 3);
  // Removing the discs with fewer than 2 contacts unloads their neighbours a little.
  CHECK(response::cell_pressure(a, m.contact) == doctest::Approx(p).epsilon(3e-2));
  CHECK(a.radius.size() + a.rattlers_removed == r.size());
  double d_mean = 0.0;
  for (double ri : a.radius) d_mean += 2.0 * ri / double(a.radius.size());
  const response::CellBalance b = response::cell_balance(a, m.contact);
  CHECK(b.max_force <= o.force_tolerance * p * d_mean * (1.0 + 1e-9));  // FIRE's tolerance
  // Unloaded from 1.2 p: no spring is left at its Coulomb cap.
  CHECK(b.max_coulomb_ratio < 1.0);
  // The springs carry load: without them the cell is far from balance.
  response::PeriodicCell bare = a;
  bare.springs.clear();
  CHECK(response::cell_balance(bare, m.contact).max_force > 1e3 * o.force_tolerance * p * d_mean);
  const response::PeriodicCell again = response::compress_frictional_cell(r, m.contact, o, 3);
  CHECK(again.x == a.x);
  CHECK(again.y == a.y);
  REQUIRE(again.springs.size() == a.springs.size());
  for (std::size_t k = 0; k < a.springs.size(); ++k) CHECK(again.springs[k].xi == a.springs[k].xi);
}

TEST_CASE("frictional cell: friction jams the discs less coordinated; without friction, as the frictionless cell") {
  const std::vector<double> r = test::cell_radii(300, 9);
  const double p = 0.5;
  const response::PeriodicCell frictionless = response::compress_cell(r, frictional_model(0.5).contact, {.pressure = p}, 4);
  const response::PeriodicCell mu0 = response::compress_frictional_cell(r, frictional_model(0.0).contact, {.pressure = p}, 4);
  const response::PeriodicCell mu1 = response::compress_frictional_cell(r, frictional_model(1.0).contact, {.pressure = p}, 4);
  const auto z_of = [](const response::PeriodicCell& c) {
    return response::periodic_cell_stiffness(c, frictional_model(0.5)).z;
  };
  const double z_frictionless = z_of(frictionless), z0 = contacts_per_disc(mu0), z1 = contacts_per_disc(mu1);
  INFO("Z frictionless " << z_frictionless << ", frictional mu 0: " << z0 << ", mu 1: " << z1);
  // Isostaticity: 2 d = 4 contacts per disc without friction, d + 1 = 3 with it (2D).
  CHECK(std::fabs(z0 - z_frictionless) < 0.15);
  CHECK(z1 < z0 - 0.3);
  CHECK(z1 > 2.9);
}

TEST_CASE("frictional cell: its stiffness is measured with its springs, in equilibrium") {
  const dem::EngineParams m = frictional_model(0.5);
  const response::PeriodicCell c = response::compress_frictional_cell(test::cell_radii(300, 13), m.contact, {.pressure = 0.5}, 8);
  const response::CellStiffness s = response::periodic_cell_stiffness(c, m);
  CHECK(s.converged);
  CHECK(s.max_opened == 0);
  CHECK(s.pressure == doctest::Approx(0.5).epsilon(3e-2));
  CHECK(s.c11 > 0.0);
  CHECK(s.c33 > 0.0);
  CHECK(s.c55 > 0.0);
  CHECK(s.c11 * s.c33 > s.c13 * s.c31);
  // The slab's snapshot carries the cell's springs on its touching pairs.
  const dem::EngineSnapshot slab = response::clamped_slab_of(c);
  std::size_t loaded = 0;
  for (const dem::ContactRecord& r : slab.pairs) {
    if (!r.touching) continue;
    const auto spring = std::find_if(c.springs.begin(), c.springs.end(),
                                     [&](const response::CellSpring& k) { return k.i == r.i && k.j == r.j; });
    REQUIRE(spring != c.springs.end());
    CHECK(r.xi == spring->xi);
    loaded += r.xi != 0.0;
  }
  CHECK(loaded > slab.touching / 2);
}

TEST_CASE("frictional cell: a law it cannot follow is refused") {
  dem::EngineParams m = frictional_model(0.5);
  m.contact.tangential_spring = dem::TangentialSpring::trapezoid;
  CHECK_THROWS_WITH_AS(response::compress_frictional_cell(test::cell_radii(100, 1), m.contact, {.pressure = 0.5}, 1),
                       doctest::Contains("rectangle"), Error);
  m = frictional_model(0.5);
  m.contact.k_t = 2.0 * m.contact.k_n;
  CHECK_THROWS_WITH_AS(response::compress_frictional_cell(test::cell_radii(100, 1), m.contact, {.pressure = 0.5}, 1),
                       doctest::Contains("k_t <= k_n"), Error);
}
