// The stiffness measured on a contact network against the analytic stiffness of a
// triangular lattice of equal discs (isotropic; affine deformation is exact there).
#include <doctest/doctest.h>

#include <cmath>

#include "dem/engine.hpp"
#include "response/network_stiffness.hpp"

using namespace gsr;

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
