#include "response/load_points.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace gsr::response {

double periodic_offset(double x, double x_load, double width) {
  double d = std::fmod(x - x_load, width);  // exact
  if (d < -0.5 * width) d += width;
  if (d >= 0.5 * width) d -= width;
  return d;
}

std::uint32_t surface_grain_at(const dem::EngineSnapshot& s, double x) {
  bool found = false;
  std::uint32_t best = 0;
  double best_top = 0.0;
  for (std::size_t i = 0; i < s.radius.size(); ++i) {
    if (s.fixed[i]) continue;
    const double r = s.radius[i];
    const double dx = periodic_offset(x, s.x[0][i], s.width);
    if (std::fabs(dx) >= r) continue;
    const double top = s.y[0][i] + std::sqrt(r * r - dx * dx);
    if (!found || top > best_top) {
      found = true;
      best = static_cast<std::uint32_t>(i);
      best_top = top;
    }
  }
  if (!found) throw Error::internal("no grain under x = " + std::to_string(x) + ": the layer has a hole");
  return best;
}

std::vector<LoadPoint> choose_load_points(const dem::EngineSnapshot& s, std::size_t count) {
  std::vector<LoadPoint> points;
  for (std::size_t k = 0; k < count; ++k) {
    LoadPoint p;
    p.target_x = (static_cast<double>(k) + 0.5) * s.width / static_cast<double>(count);
    p.disc = surface_grain_at(s, p.target_x);
    for (const LoadPoint& q : points)
      if (q.disc == p.disc)
        throw Error::input("two load points fall on the same surface grain",
                           {"", "overload.load_points_per_sample", std::to_string(count),
                            "fewer load points (at most about width / largest diameter)"});
    p.x = s.x[0][p.disc] - s.width * std::floor(s.x[0][p.disc] / s.width);
    p.y = s.y[0][p.disc];
    points.push_back(p);
  }
  return points;
}

}  // namespace gsr::response
