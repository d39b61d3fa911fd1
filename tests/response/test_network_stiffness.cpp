// The stiffness measured on a contact network against the analytic stiffness of a
// triangular lattice of equal discs (isotropic; affine deformation is exact there).
#include <doctest/doctest.h>

#include <cmath>

#include "core/error.hpp"
#include "dem/engine.hpp"
#include "response/network_stiffness.hpp"

using namespace gsr;

namespace {

// Rows of discs of radius 1/2, spacing a a hair below their diameter (a compressed,
// stressed lattice), periodic in x, the first and the last row fixed; no gravity.
struct Lattice {
  dem::Packing packing;
  dem::EngineParams model;
};
Lattice triangular_lattice() {
  const int columns = 10, rows = 80;
  const double r = 0.5, a = 2.0 * r * (1.0 - 1e-4), row_height = a * std::sqrt(3.0) / 2.0;
  Lattice l;
  l.packing.width = columns * a;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i)
      l.packing.add(r, (i + 0.5 * (j % 2)) * a, j * row_height, j == 0 || j == rows - 1);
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
  const double scale = 2.0 / std::sqrt(3.0), kn = l.model.contact.k_n, kt = l.model.contact.k_t;
  const double c11 = scale * (9.0 / 8.0 * kn + 3.0 / 8.0 * kt), c13 = scale * 3.0 / 8.0 * (kn - kt),
               c55 = scale * 3.0 / 8.0 * (kn + kt);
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
  // Rows of discs of radius 1/2, spacing a a hair below their diameter (a compressed,
  // stressed lattice), periodic in x, the first and the last row fixed; no gravity.
  const int columns = 10, rows = 80;
  const double r = 0.5, a = 2.0 * r * (1.0 - 1e-4), row_height = a * std::sqrt(3.0) / 2.0;
  dem::Packing p;
  p.width = columns * a;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i)
      p.add(r, (i + 0.5 * (j % 2)) * a, j * row_height, j == 0 || j == rows - 1);
  dem::EngineParams model;
  model.gravity = 0.0;
  model.contact.k_n = 1000.0;
  model.contact.k_t = 500.0;
  model.contact.mu = 0.5;
  model.contact.zeta = 1.0;
  model.dt = dem::pi * std::sqrt(0.5 * dem::pi * r * r / model.contact.k_n) / 50.0;
  model.skin = 0.2;
  const dem::Engine engine(p, model);
  const response::NetworkStiffness c = response::network_stiffness(engine.snapshot(), model);

  // Bonds at 0, 60, 120 degrees, three per cell of area a^2 sqrt(3) / 2, each a normal
  // spring k_n and a tangential one k_t; the discs turn with the lattice under shear:
  //   C11 = C33 = (a^2/A) (9/8 k_n + 3/8 k_t),  C13 = (a^2/A) 3/8 (k_n - k_t),
  //   C55 = (a^2/A) 3/8 (k_n + k_t)  [= (C11 - C13) / 2: isotropic]
  // (the prestress changes them by about the overlap / a = 1e-4).
  const double scale = 2.0 / std::sqrt(3.0), kn = model.contact.k_n, kt = model.contact.k_t;
  const double c11 = scale * (9.0 / 8.0 * kn + 3.0 / 8.0 * kt), c13 = scale * 3.0 / 8.0 * (kn - kt),
               c55 = scale * 3.0 / 8.0 * (kn + kt);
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
