#pragma once
// The pair search and the geometry of a cell periodic in x and y, shared by its
// frictionless and frictional compressions (periodic_cell.cpp, frictional_cell.cpp).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/contact_law.hpp"
#include "response/periodic_cell.hpp"

namespace gsr::response {

// A pair of discs closer than the sum of their radii plus a reach, with the periodic shifts
// of the nearest image: separation (x_j - x_i + sx, y_j - y_i + sy).
struct NearPair {
  std::uint32_t i, j;
  double sx, sy;
};

// Every pair within `reach` of touching, in (i, j) order, i < j; positions in the cell.
std::vector<NearPair> near_pairs(const PeriodicCell& c, double reach);

// v brought into [0, period).
double wrap(double v, double period);

// The cell resized (and its discs with it) to solid fraction phi; the springs are kept
// (an isotropic rescaling moves no contact point along its tangent).
void resize(PeriodicCell& c, double disc_area, double phi);

// The checks both compressions make of their inputs (bad input: exit 2), and their
// start: the discs at uniform random positions (x then y per disc) in a square cell of
// solid fraction phi. Returns the discs' total area.
void check_cell_inputs(const std::vector<double>& radius, const dem::ContactCoefficients& law, double pressure);
double random_cell(PeriodicCell& c, const std::vector<double>& radius, double phi, std::uint64_t seed);

// Removes the discs with fewer than min_contacts contacts, until none is left, renumbering
// the springs of the discs kept. Returns how many went.
std::size_t remove_rattlers(PeriodicCell& c, std::size_t min_contacts);

}  // namespace gsr::response
