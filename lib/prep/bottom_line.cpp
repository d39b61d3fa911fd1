#include "prep/bottom_line.hpp"

namespace gsr::prep {

RandomStream sample_stream(const PrepareParams& params, std::int64_t sample, std::string_view purpose) {
  const std::string tag = sample_tag(sample);
  return RandomStream(derive_seed(static_cast<std::uint64_t>(params.seed), {params.preparation, tag, purpose}));
}

double draw_radius(const GrainsParams& g, RandomStream& rng) {
  return rng.uniform(g.r_min, g.r_min * g.r_max_over_r_min);
}

dem::Packing bottom_line(double target_width, const GrainsParams& grains, RandomStream& rng) {
  dem::Packing p;
  double x = 0.0;
  while (x < target_width) {
    const double r = draw_radius(grains, rng);
    p.add(r, x + r, 0.0, /*is_fixed=*/true);
    x += 2.0 * r;
  }
  p.width = x;
  return p;
}

}  // namespace gsr::prep
