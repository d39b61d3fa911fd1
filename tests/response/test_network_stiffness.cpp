// The stiffness measured on a contact network against the analytic stiffness of a
// triangular lattice of equal discs (isotropic; affine deformation is exact there).
#include <doctest/doctest.h>

#include <cmath>

#include "core/error.hpp"
#include "dem/engine.hpp"
#include "response/network_stiffness.hpp"
#include "triangular_lattice.hpp"

using namespace gsr;

namespace {

// The triangular lattice a hair below touching (a compressed, stressed lattice), 10 x 80
// discs of radius 1/2, its first and last rows fixed; no gravity.
struct Lattice {
  dem::Packing packing;
  dem::EngineParams model;
};
Lattice triangular_lattice() {
  const double r = 0.5;
  Lattice l;
  l.packing = test::triangular_layer(10, 80, 1e-4);
  l.model.gravity = 0.0;
  l.model.contact.k_n = 1000.0;
  l.model.contact.k_t = 500.0;
  l.model.contact.mu = 0.5;
  l.model.contact.zeta = 1.0;
  l.model.dt = dem::pi * std::sqrt(0.5 * dem::pi * r * r / l.model.contact.k_n) / 50.0;
  l.model.skin = 0.2;
  return l;
}

}  // namespace

TEST_CASE("network stiffness in height bands: each band of a triangular lattice has the analytic constants") {
  const Lattice l = triangular_lattice();
  const dem::Engine engine(l.packing, l.model);
  const auto [c11, c13, c55] = test::triangular_lattice_constants(l.model.contact.k_n, l.model.contact.k_t);
  const response::StiffnessProfile profile = response::network_stiffness_profile(engine.snapshot(), l.model, 2);
  CHECK(profile.converged);
  CHECK(profile.max_opened == 0);
  REQUIRE(profile.bands.size() == 2);
  for (const response::BandStiffness& b : profile.bands) {
    MESSAGE("band " << b.y_lo << "-" << b.y_hi << ": C11 " << b.c11 << " C33 " << b.c33 << " C13 " << b.c13 << " C31 "
                    << b.c31 << " C55 " << b.c55 << ", strain zz / imposed " << b.zz_strain);
    // A band cuts through rows of bonds at its edges: one half-row in about 68, 1.5 %.
    CHECK(b.c11 == doctest::Approx(c11).epsilon(0.03));
    CHECK(b.c33 == doctest::Approx(c11).epsilon(0.03));
    CHECK(b.c13 == doctest::Approx(c13).epsilon(0.03));
    CHECK(b.c31 == doctest::Approx(c13).epsilon(0.03));
    CHECK(b.c55 == doctest::Approx(c55).epsilon(0.03));
    CHECK(b.zz_strain == doctest::Approx(1.0).epsilon(0.01));  // a homogeneous medium strains as imposed
    CHECK(b.grains > 0);
  }
  // Too many bands for the slab: refused, naming the option.
  CHECK_THROWS_WITH_AS(response::network_stiffness_profile(engine.snapshot(), l.model, 100),
                       doctest::Contains("--bands"), Error);
}

TEST_CASE("network stiffness of a triangular lattice: the analytic C11, C13, C33, C55") {
  const Lattice l = triangular_lattice();
  const dem::Engine engine(l.packing, l.model);
  const response::NetworkStiffness c = response::network_stiffness(engine.snapshot(), l.model);

  // (the prestress changes the constants by about the overlap / a = 1e-4).
  const auto [c11, c13, c55] = test::triangular_lattice_constants(l.model.contact.k_n, l.model.contact.k_t);
  MESSAGE("C11 " << c.c11 << " C33 " << c.c33 << " C13 " << c.c13 << " C31 " << c.c31 << " C55 " << c.c55
                 << " (analytic " << c11 << ", " << c13 << ", " << c55 << ")");
  CHECK(c.converged);
  CHECK(c.max_opened == 0);
  CHECK(c.max_at_coulomb == 0);
  // The band of measured contacts cuts through rows of bonds at its two edges: under 1 % here.
  CHECK(c.c11 == doctest::Approx(c11).epsilon(0.015));
  CHECK(c.c33 == doctest::Approx(c11).epsilon(0.015));
  CHECK(c.c13 == doctest::Approx(c13).epsilon(0.015));
  CHECK(c.c31 == doctest::Approx(c13).epsilon(0.015));
  CHECK(c.c55 == doctest::Approx(c55).epsilon(0.015));
  CHECK(c.c13 == doctest::Approx(c.c31).epsilon(1e-3));  // an elastic network: symmetric
  CHECK(c.free_grains > 0);
}
