#include "prep/rain_like.hpp"

#include <cmath>

#include "core/error.hpp"
#include "prep/bottom_line.hpp"
#include "prep/model.hpp"

namespace gsr::prep {

dem::Packing rain_like_start(const PrepareParams& params, std::int64_t sample) {
  const GrainsParams& g = params.grains;
  const RainLikeParams& rl = params.rain_like.value();
  RandomStream bottom_rng = sample_stream(params, sample, "bottom");
  RandomStream radii_rng = sample_stream(params, sample, "radii");
  RandomStream velocity_rng = sample_stream(params, sample, "velocities");

  dem::Packing p = bottom_line(target_width(g, params.box), g, bottom_rng);
  const double d_max = 2.0 * g.r_min * g.r_max_over_r_min;
  const double pitch = rl.grid_spacing_over_d_max * d_max;
  const auto columns = static_cast<std::int64_t>(std::floor(p.width / pitch));
  if (columns < 1)
    throw Error::input("box too narrow for the grid of grains",
                       {.key = "rain_like.grid_spacing_over_d_max",
                        .value = params::format_number(rl.grid_spacing_over_d_max),
                        .expected = "a grid pitch at most the width " + params::format_number(p.width)});
  const double dx = p.width / static_cast<double>(columns);
  const double y0 = 0.5 * d_max + pitch;  // above the tallest possible bottom disc
  const double v = rl.initial_speed * std::sqrt(g.gravity * g.r_min);
  for (std::int64_t k = 0; k < g.count; ++k) {
    const double r = draw_radius(g, radii_rng);
    const double x = (static_cast<double>(k % columns) + 0.5) * dx;
    const double y = y0 + pitch * static_cast<double>(k / columns);
    const double vx = velocity_rng.uniform(-v, v);
    const double vy = velocity_rng.uniform(-v, v);
    p.add(r, x, y, /*is_fixed=*/false, vx, vy);
  }
  return p;
}

}  // namespace gsr::prep
