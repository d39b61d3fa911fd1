#include "response/cell_pairs.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/rng.hpp"

namespace gsr::response {

namespace {

double nearest_image(double d, double period) { return d > 0.5 * period ? -period : (d < -0.5 * period ? period : 0.0); }

}  // namespace

// Cells of a grid at least one reach plus a largest diameter wide, searched 3 x 3.
std::vector<NearPair> near_pairs(const PeriodicCell& c, double reach) {
  const std::size_t n = c.radius.size();
  const double r_max = *std::max_element(c.radius.begin(), c.radius.end());
  const double size = 2.0 * r_max + reach;
  const auto nx = static_cast<long>(std::floor(c.width / size)), ny = static_cast<long>(std::floor(c.height / size));
  if (nx < 3 || ny < 3) throw Error::input("cell too small for its discs", {.key = "cell", .expected = "at least 3 largest diameters wide"});
  std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(nx * ny));
  const auto column = [&](double x) { return std::min(nx - 1, static_cast<long>(std::floor(x / c.width * nx))); };
  const auto row = [&](double y) { return std::min(ny - 1, static_cast<long>(std::floor(y / c.height * ny))); };
  for (std::size_t i = 0; i < n; ++i) grid[row(c.y[i]) * nx + column(c.x[i])].push_back(static_cast<std::uint32_t>(i));
  std::vector<NearPair> out;
  for (std::size_t i = 0; i < n; ++i) {
    const long cx = column(c.x[i]), cy = row(c.y[i]);
    for (long oy = -1; oy <= 1; ++oy)
      for (long ox = -1; ox <= 1; ++ox)
        for (std::uint32_t j : grid[((cy + oy + ny) % ny) * nx + (cx + ox + nx) % nx]) {
          if (j <= i) continue;
          const double dx0 = c.x[j] - c.x[i], dy0 = c.y[j] - c.y[i];
          const double sx = nearest_image(dx0, c.width), sy = nearest_image(dy0, c.height);
          const double dx = dx0 + sx, dy = dy0 + sy, touch = c.radius[i] + c.radius[j] + reach;
          if (dx * dx + dy * dy < touch * touch) out.push_back({static_cast<std::uint32_t>(i), j, sx, sy});
        }
  }
  std::sort(out.begin(), out.end(), [](const NearPair& a, const NearPair& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  return out;
}

double wrap(double v, double period) {
  const double w = v - period * std::floor(v / period);
  return w < period ? w : 0.0;  // floor's round-off can leave exactly one period
}

void resize(PeriodicCell& c, double disc_area, double phi) {
  const double side = std::sqrt(disc_area / phi), scale = side / c.width;
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    c.x[i] = wrap(c.x[i] * scale, side);
    c.y[i] = wrap(c.y[i] * scale, side);
  }
  c.width = c.height = side;
}

void check_cell_inputs(const std::vector<double>& radius, const dem::ContactCoefficients& law, double pressure) {
  if (radius.size() < 16) throw Error::input("too few discs for a periodic cell", {.key = "radius", .value = std::to_string(radius.size()), .expected = "at least 16"});
  if (law.normal_law != 0)
    throw Error::input("the periodic cell is compressed with the linear normal law only",
                       {.key = "model.normal_law", .value = std::to_string(law.normal_law), .expected = "the linear law"});
  if (!(pressure > 0.0 && law.k_n > 0.0))
    throw Error::input("a periodic cell needs a positive pressure and stiffness", {.key = "pressure", .value = std::to_string(pressure), .expected = "> 0"});
}

double random_cell(PeriodicCell& c, const std::vector<double>& radius, double phi, std::uint64_t seed) {
  c.radius = radius;
  double disc_area = 0.0;
  for (double r : radius) disc_area += dem::pi * r * r;
  c.width = c.height = std::sqrt(disc_area / phi);
  RandomStream rng(seed);
  for (std::size_t i = 0; i < radius.size(); ++i) {
    c.x.push_back(rng.uniform(0.0, c.width));
    c.y.push_back(rng.uniform(0.0, c.height));
  }
  return disc_area;
}

std::size_t remove_rattlers(PeriodicCell& c, std::size_t min_contacts) {
  std::size_t removed = 0;
  for (;;) {
    std::vector<std::size_t> contacts(c.radius.size(), 0);
    for (const NearPair& p : near_pairs(c, 0.0)) {
      const double dx = c.x[p.j] - c.x[p.i] + p.sx, dy = c.y[p.j] - c.y[p.i] + p.sy, reach = c.radius[p.i] + c.radius[p.j];
      if (dx * dx + dy * dy < reach * reach) ++contacts[p.i], ++contacts[p.j];
    }
    PeriodicCell kept;
    kept.width = c.width;
    kept.height = c.height;
    kept.rattlers_removed = c.rattlers_removed;
    std::vector<std::uint32_t> index(c.radius.size(), UINT32_MAX);
    for (std::size_t i = 0; i < c.radius.size(); ++i)
      if (contacts[i] >= min_contacts) {
        index[i] = static_cast<std::uint32_t>(kept.radius.size());
        kept.x.push_back(c.x[i]);
        kept.y.push_back(c.y[i]);
        kept.radius.push_back(c.radius[i]);
      }
    if (kept.radius.size() == c.radius.size()) return removed;
    for (const CellSpring& s : c.springs)
      if (index[s.i] != UINT32_MAX && index[s.j] != UINT32_MAX)
        kept.springs.push_back({index[s.i], index[s.j], s.xi, s.sliding});
    removed += c.radius.size() - kept.radius.size();
    c = std::move(kept);
  }
}

}  // namespace gsr::response
