// The bottom of the box: a horizontal line of fixed discs of the same size law, touching
// each other (also across the periodic boundary), so that no grain can fall through.
#pragma once

#include <cstdint>
#include <string_view>

#include "core/rng.hpp"
#include "core/workflow.hpp"
#include "dem/state.hpp"

namespace gsr::prep {

// Discs with radii drawn from `rng` are laid side by side at y = 0 until their diameters
// reach `target_width`; the periodic width is then the exact sum of the diameters, so the
// last disc touches the first. Returns a packing holding only the fixed line.
dem::Packing bottom_line(double target_width, const GrainsParams& grains, RandomStream& rng);

// The random stream of one purpose ("bottom", "radii", ...) of one sample: seeded from
// (workflow seed, preparation, sample tag, purpose), so each sample and purpose is
// independent of the others.
RandomStream sample_stream(const PrepareParams& params, std::int64_t sample, std::string_view purpose);

// Radius uniform in [r_min, r_max_over_r_min r_min].
double draw_radius(const GrainsParams& grains, RandomStream& rng);

}  // namespace gsr::prep
