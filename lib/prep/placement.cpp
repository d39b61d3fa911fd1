#include "prep/placement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/det_math.hpp"
#include "core/error.hpp"
#include "prep/grain_by_grain.hpp"

namespace gsr::prep {

Spot drop_spot(const PileView& pile, double r, RandomStream& rng) {
  const double x = rng.uniform(0.0, pile.width);
  return {x, landing_height(pile.x, pile.y, pile.radius, pile.width, r, x)};
}

std::vector<std::uint32_t> outer_surface(const PileView& pile, double r_min) {
  const double w = pile.width;
  const auto m = static_cast<std::size_t>(std::ceil(8.0 * w / r_min));
  const double step = w / static_cast<double>(m);
  std::vector<double> top(m, -std::numeric_limits<double>::infinity());
  std::vector<std::int64_t> owner(m, -1);
  for (std::size_t k = 0; k < pile.radius.size(); ++k) {
    const double xk = pile.x[k] - w * std::floor(pile.x[k] / w), rk = pile.radius[k];
    // the sample points under disc k: (s + 1/2) step within rk of xk, periodically
    const auto first = static_cast<std::int64_t>(std::ceil((xk - rk) / step - 0.5));
    const auto last = static_cast<std::int64_t>(std::floor((xk + rk) / step - 0.5));
    for (std::int64_t s = first; s <= last; ++s) {
      const double dx = (static_cast<double>(s) + 0.5) * step - xk;
      const double height = pile.y[k] + std::sqrt(std::max(0.0, rk * rk - dx * dx));
      const auto slot = static_cast<std::size_t>(((s % std::int64_t(m)) + std::int64_t(m)) % std::int64_t(m));
      if (height > top[slot]) {
        top[slot] = height;
        owner[slot] = static_cast<std::int64_t>(k);
      }
    }
  }
  std::vector<std::uint32_t> surface;
  for (std::int64_t k : owner)
    if (k >= 0) surface.push_back(static_cast<std::uint32_t>(k));
  std::sort(surface.begin(), surface.end());
  surface.erase(std::unique(surface.begin(), surface.end()), surface.end());
  return surface;
}

Spot surface_contact_spot(const PileView& pile, double r, double r_min, RandomStream& rng) {
  const std::vector<std::uint32_t> surface = outer_surface(pile, r_min);
  const double w = pile.width;
  const auto free_of_others = [&](std::uint32_t support, double x, double y) {
    for (std::size_t k = 0; k < pile.radius.size(); ++k) {
      if (k == support) continue;
      double dx = x - pile.x[k];
      dx -= w * std::floor(dx / w + 0.5);
      const double dy = y - pile.y[k], reach = r + pile.radius[k];
      if (dx * dx + dy * dy < reach * reach) return false;
    }
    return true;
  };
  constexpr int kGrains = 1000, kAngles = 64;
  for (int g = 0; g < kGrains && !surface.empty(); ++g) {
    const std::uint32_t k = surface[rng.uniform_index(surface.size())];
    const double reach = r + pile.radius[k];
    for (int a = 0; a < kAngles; ++a) {
      const double angle = det::pi * rng.uniform01();  // over the upper half: 0 (+x) to pi (-x)
      const double x = pile.x[k] + reach * det::cos(angle), y = pile.y[k] + reach * det::sin(angle);
      if (free_of_others(k, x, y)) return {x - w * std::floor(x / w), y};
    }
  }
  throw Error::internal("grain-by-grain: no free spot on the outer surface",
                        {.key = "grain_by_grain.placement", .value = "surface-contact",
                         .expected = "room above the pile"});
}

}  // namespace gsr::prep
