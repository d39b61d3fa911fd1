// The gravity-free periodic cell: its compression reaches the pressure asked for, its
// stiffness is the triangular lattice's analytic one, and on a disordered cell C13 = C31
// up to the prestress terms, as an elastic network's must.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "response/network_stiffness.hpp"
#include "response/periodic_cell.hpp"
#include "cell_radii.hpp"
#include "response/static_network.hpp"
#include "triangular_lattice.hpp"

using namespace gsr;

namespace {

dem::EngineParams linear_model() {
  dem::EngineParams m;
  m.gravity = 0.0;
  m.contact.k_n = 1000.0;
  m.contact.k_t = 500.0;
  m.contact.mu = 0.5;
  m.dt = 1e-3;
  return m;
}

// Equal discs of radius 1/2 on a triangular lattice a hair denser than touching,
// periodic in both directions (an even number of rows).
response::PeriodicCell triangular_cell(int columns, int rows) {
  const double r = 0.5, a = 2.0 * r * (1.0 - 1e-4), row_height = a * std::sqrt(3.0) / 2.0;
  response::PeriodicCell c;
  c.width = columns * a;
  c.height = rows * row_height;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      c.x.push_back((i + 0.5 * (j % 2) + 0.25) * a);
      c.y.push_back((j + 0.5) * row_height);
      c.radius.push_back(r);
    }
  return c;
}

}  // namespace

TEST_CASE("periodic cell: a triangular lattice has the analytic constants, C13 = C31") {
  const dem::EngineParams m = linear_model();
  const response::CellStiffness c = response::periodic_cell_stiffness(triangular_cell(12, 14), m);
  const auto [c11, c13, c55] = test::triangular_lattice_constants(m.contact.k_n, m.contact.k_t);
  CHECK(c.converged);
  CHECK(c.max_opened == 0);
  CHECK(c.rattlers == 0);
  CHECK(c.z == doctest::Approx(6.0));
  // The prestress (overlap 1e-4 of a diameter) moves the constants by about 1e-4.
  CHECK(c.c11 == doctest::Approx(c11).epsilon(1e-3));
  CHECK(c.c33 == doctest::Approx(c11).epsilon(1e-3));
  CHECK(c.c13 == doctest::Approx(c13).epsilon(1e-3));
  CHECK(c.c31 == doctest::Approx(c13).epsilon(1e-3));
  CHECK(c.c55 == doctest::Approx(c55).epsilon(1e-3));
}

TEST_CASE("periodic cell: the compression reaches the pressure, in equilibrium, the same bits again") {
  const dem::EngineParams m = linear_model();
  const std::vector<double> r = test::cell_radii(400, 11);
  const double p = 0.5;  // overlaps of about p / k_n = 5e-4 of a diameter
  const response::PeriodicCell a = response::compress_cell(r, m.contact, {.pressure = p}, 7);
  CHECK(response::cell_pressure(a, m.contact) == doctest::Approx(p).epsilon(2e-3));
  CHECK(a.radius.size() + a.rattlers_removed == r.size());
  CHECK(a.rattlers_removed < r.size() / 10);
  for (std::size_t i = 0; i < a.radius.size(); ++i) {
    CHECK(a.x[i] >= 0.0);
    CHECK(a.x[i] < a.width);
    CHECK(a.y[i] >= 0.0);
    CHECK(a.y[i] < a.height);
  }
  const response::PeriodicCell b = response::compress_cell(r, m.contact, {.pressure = p}, 7);
  CHECK(a.x == b.x);
  CHECK(a.y == b.y);
  CHECK(a.width == b.width);

  SUBCASE("its stiffness: C13 = C31 up to the prestress, the pressure that of the springs") {
    const response::CellStiffness c = response::periodic_cell_stiffness(a, m);
    CHECK(c.converged);
    CHECK(c.max_opened == 0);
    CHECK(c.pressure == doctest::Approx(p).epsilon(2e-3));
    MESSAGE("C11 " << c.c11 << " C33 " << c.c33 << " C13 " << c.c13 << " C31 " << c.c31 << " C55 " << c.c55
                   << " Z " << c.z << " rattlers " << c.rattlers);
    CHECK(c.z > 4.0);  // no rattler: every disc has 3 contacts or more
    CHECK(c.rattlers == 0);
    // The Cauchy stress of a prestressed network is not symmetric in (13, 31) by terms of
    // the order of the pressure: a few p here, against a C33 of several hundred p.
    CHECK(std::fabs(c.c13 - c.c31) < 5.0 * p);
    CHECK(std::fabs(c.c11 - c.c33) < 0.2 * c.c33);  // isotropic up to the sample's disorder
  }

  SUBCASE("its slab: every mobile disc keeps its contacts and its equilibrium") {
    const dem::EngineSnapshot slab = response::clamped_slab_of(a);
    const response::StaticNetwork net(slab, m);
    const response::StaticState s = net.state();
    const std::vector<double> none(a.radius.size(), 0.0);
    const response::StaticForces f = net.forces(s, none, none);
    double largest = 0.0;
    std::size_t mobile = 0;
    for (std::size_t i = 0; i < a.radius.size(); ++i)
      if (!slab.fixed[i]) largest = std::max({largest, std::fabs(f.fx[i]), std::fabs(f.fy[i])}), ++mobile;
    CHECK(mobile > a.radius.size() / 2);
    CHECK(largest < 1e-6 * p);
  }
}

TEST_CASE("clamp tests: a lattice layer and its cell, the same numbers with 1 and 2 threads") {
  // A triangular lattice layer of equal discs under gravity, periodic in x, its first and
  // last rows fixed; its cell is compressed from random positions.
  // Precompressed (overlaps 2e-3 of a diameter) so that no contact opens under the weight.
  const double r = 0.5;
  const dem::Packing packing = test::triangular_layer(10, 60, 2e-3);
  dem::EngineParams m = linear_model();
  m.gravity = 0.02;  // P about k_n / 1000, as in the layers
  m.contact.zeta = 1.0;
  m.dt = dem::pi * std::sqrt(0.5 * dem::pi * r * r / m.contact.k_n) / 50.0;
  m.skin = 0.2;
  const dem::Engine engine(packing, m);
  std::vector<response::ClampTestInput> inputs{{"a", engine.snapshot(), m, 1}, {"b", engine.snapshot(), m, 2}};
  const std::vector<response::ClampTest> one = response::clamp_tests(inputs, 1), two = response::clamp_tests(inputs, 2);
  REQUIRE(one.size() == 2);
  for (int k = 0; k < 2; ++k) {
    CHECK(one[k].cell.c13 == two[k].cell.c13);
    CHECK(one[k].cell_slab.c31 == two[k].cell_slab.c31);
    CHECK(one[k].layer_band.c13 == two[k].layer_band.c13);
    CHECK(one[k].cell_solid_fraction == two[k].cell_solid_fraction);
  }
  CHECK(one[0].cell.c11 != one[1].cell.c11);  // two seeds, two cells
  // The lattice layer itself, homogeneous: C13 = C31 through the clamps, both the analytic
  // constant up to the precompression's geometric terms (f_n / L = 2e-3 k_n: a few %).
  CHECK(one[0].layer.c31 == doctest::Approx(one[0].layer.c13).epsilon(1e-3));
  CHECK(one[0].layer.c13 == doctest::Approx(test::triangular_lattice_constants(m.contact.k_n, m.contact.k_t).c13).epsilon(0.05));
  CHECK(one[0].cell.pressure == doctest::Approx(0.5 * one[0].unit).epsilon(3e-3));
}
