// Where the overloads go: grains of the top surface, spread evenly across the periodic
// width so that each response is measured far from the others' load points (each
// overload starts from the same equilibrated state, so they are independent anyway; the
// spread keeps them from sampling the same few grains).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/engine.hpp"

namespace gsr::response {

struct LoadPoint {
  std::uint32_t disc = 0;   // the loaded grain
  double x = 0.0, y = 0.0;  // its centre (x wrapped into [0, W))
  double target_x = 0.0;    // where it was looked for
};

// The grain seen from above at horizontal position x: of the mobile discs whose
// horizontal extent covers x (periodic images included), the one whose upper edge is
// highest there. Throws gsr::Error::internal if no disc covers x.
std::uint32_t surface_grain_at(const dem::EngineSnapshot& s, double x);

// count load points at x_k = (k + 1/2) W / count, k = 0 .. count-1. Two targets that hit
// the same grain are a bad-input error (too many load points for the width).
std::vector<LoadPoint> choose_load_points(const dem::EngineSnapshot& s, std::size_t count);

// Separation x - x_load brought into [-W/2, W/2): the nearest periodic image.
double periodic_offset(double x, double x_load, double width);

}  // namespace gsr::response
