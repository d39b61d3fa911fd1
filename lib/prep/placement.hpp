// Where the next grain of a grain-by-grain deposition goes. The paper: "each grain is
// deposited individually with no initial velocity, by choosing a random initial position
// in contact with a grain already present at the outer surface". Two readings
// (grain_by_grain.placement, docs/preparation.md):
//   drop             a horizontal position uniform over the width, the grain at the height
//                    where it first touches the pile coming down vertically (it rests on
//                    the highest grain under it);
//   surface-contact  a grain of the outer surface chosen at random, the new grain touching
//                    it at an angle uniform over its upper half that overlaps no grain.
// The outer surface: the grains that are the highest at some of the sample points
// x_m = (m + 1/2) W / M, M = ceil(8 W / r_min), i.e. those seen from vertically above.
#pragma once

#include <cstdint>
#include <vector>

#include "core/rng.hpp"

namespace gsr::prep {

// The discs of the pile as they are: centres, radii, periodic width.
struct PileView {
  const std::vector<double>& x;
  const std::vector<double>& y;
  const std::vector<double>& radius;
  double width;
};

struct Spot {
  double x, y;
};

Spot drop_spot(const PileView& pile, double r, RandomStream& rng);

// The outer surface, in increasing disc index.
std::vector<std::uint32_t> outer_surface(const PileView& pile, double r_min);

// Throws an internal error if no free spot is found after many tries (a pile without room
// above its surface cannot happen in an open box).
Spot surface_contact_spot(const PileView& pile, double r, double r_min, RandomStream& rng);

}  // namespace gsr::prep
