// Rain-like (RL) preparation (Atman et al. 2005): all grains start at the nodes of a
// regular grid above the bottom line and are released at once with random velocities.
// This protocol has no dynamics of its own: prepare writes the initial state, and
// equilibrate lets it fall and settle.
#pragma once

#include <cstdint>

#include "core/workflow.hpp"
#include "dem/state.hpp"

namespace gsr::prep {

// Grid: columns nx = floor(W / (s d_max)) across the periodic width (spacing W / nx >= s d_max),
// rows s d_max apart, the first row s d_max above the top of the bottom line; s =
// rain_like.grid_spacing_over_d_max >= 1, so no two grains overlap. Velocity components
// uniform in [-v, v] sqrt(g r_min), no rotation. Streams: "<prep>/<sample>/bottom",
// ".../radii", ".../velocities".
dem::Packing rain_like_start(const PrepareParams& params, std::int64_t sample);

}  // namespace gsr::prep
