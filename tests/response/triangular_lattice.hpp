// The triangular lattice of equal discs that the stiffness tests measure, and its analytic
// elastic constants.
#pragma once

#include <cmath>

#include "dem/state.hpp"

namespace gsr::test {

// Rows of discs of radius 1/2, spacing a = (1 - compression) diameters (a compressed,
// stressed lattice), periodic in x, the first and the last row fixed.
inline dem::Packing triangular_layer(int columns, int rows, double compression) {
  const double r = 0.5, a = 2.0 * r * (1.0 - compression), row_height = a * std::sqrt(3.0) / 2.0;
  dem::Packing p;
  p.width = columns * a;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) p.add(r, (i + 0.5 * (j % 2)) * a, j * row_height, j == 0 || j == rows - 1);
  return p;
}

// Bonds at 0, 60, 120 degrees, three per cell of area a^2 sqrt(3) / 2, each a normal
// spring k_n and a tangential one k_t; the discs turn with the lattice under shear:
//   C11 = C33 = (a^2/A) (9/8 k_n + 3/8 k_t),  C13 = (a^2/A) 3/8 (k_n - k_t),
//   C55 = (a^2/A) 3/8 (k_n + k_t)  [= (C11 - C13) / 2: isotropic]
// without prestress (a compression c changes them by about c).
struct LatticeConstants {
  double c11, c13, c55;
};
inline LatticeConstants triangular_lattice_constants(double k_n, double k_t) {
  const double scale = 2.0 / std::sqrt(3.0);
  return {scale * (9.0 / 8.0 * k_n + 3.0 / 8.0 * k_t), scale * 3.0 / 8.0 * (k_n - k_t), scale * 3.0 / 8.0 * (k_n + k_t)};
}

}  // namespace gsr::test
