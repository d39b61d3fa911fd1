#include "dem/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "core/error.hpp"

namespace gsr::dem {

bool NeighborList::needs_rebuild(const ParticleState& s) const {
  if (x_ref_.size() != s.size()) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  const double* x = s.x[0].data();
  const double* y = s.y[0].data();
  const double* xr = x_ref_.data();
  const double* yr = y_ref_.data();
  // Two discs at a time, in blocks without an exit inside a block (this runs every step;
  // the answer is the same as disc by disc).
  // The compiler's 128-bit vectors (SSE2, NEON): the same comparisons as disc by disc.
  using Pack = double __attribute__((vector_size(16)));
  using PackBits = decltype(Pack{} < Pack{});
  const auto load = [](const double* p) {
    Pack v;
    std::memcpy(&v, p, sizeof v);
    return v;
  };
  const std::size_t n = s.size();
  const Pack limit = {limit2, limit2};
  constexpr std::size_t block = 256;
  std::size_t i = 0;
  for (; i + block <= n; i += block) {
    PackBits moved = {0, 0};
    for (std::size_t k = i; k < i + block; k += 2) {
      const Pack dx = load(x + k) - load(xr + k);
      const Pack dy = load(y + k) - load(yr + k);
      moved |= (dx * dx + dy * dy) > limit;
    }
    if (moved[0] | moved[1]) return true;
  }
  for (; i < n; ++i) {
    const double dx = x[i] - xr[i], dy = y[i] - yr[i];
    if (dx * dx + dy * dy > limit2) return true;
  }
  return false;
}

void NeighborList::rebuild(ParticleState& s, const Box& box, const ContactCoefficients& p) {
  const std::size_t n = s.size();
  ++rebuilds_;
  double* x = s.x[0].data();
  const double* y = s.y[0].data();
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw Error::internal("blow-up: non-finite disc position at a neighbour-list build",
                            {"", "disc " + std::to_string(i), "", "finite"});
    x[i] = box.wrap(x[i]);
  }

  // Cell grid: square-ish cells at least as wide as the largest cut-off 2 R_max + skin,
  // so that every candidate of a disc lies in its own or an adjacent cell.
  double r_max = 0.0, y_min = 0.0, y_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    r_max = std::max(r_max, s.radius[i]);
    if (i == 0 || y[i] < y_min) y_min = y[i];
    if (i == 0 || y[i] > y_max) y_max = y[i];
  }
  const double reach = 2.0 * r_max + skin_;
  const std::size_t nx = std::max<std::size_t>(1, std::size_t(box.width / reach));
  const double cell_w = box.width / double(nx);
  const double span = y_max - y_min;
  if (!std::isfinite(span) || span / reach > 64.0 * double(n) + 4096.0)
    throw Error::internal("discs spread too far in y for the cell grid (blow-up?)",
                          {"", "y range", std::to_string(y_min) + " .. " + std::to_string(y_max),
                           ""});
  const std::size_t ny = std::size_t(span / reach) + 1;
  const std::size_t ncell = nx * ny;

  // Counting sort of the discs by cell; within a cell, ascending index.
  cell_start_.assign(ncell + 1, 0);
  cell_of_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t cx = std::min(nx - 1, std::size_t(x[i] / cell_w));
    std::size_t cy = std::min(ny - 1, std::size_t((y[i] - y_min) / reach));
    cell_of_[i] = std::uint32_t(cy * nx + cx);
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_members_.resize(n);
  fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) cell_members_[fill_[cell_of_[i]]++] = std::uint32_t(i);

  // Candidates of each i (j > i) from the 3x3 block of cells; x neighbours wrap around and
  // are de-duplicated when there are fewer than 3 columns.
  fresh_.clear();
  const double half_w = 0.5 * box.width;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t cx = cell_of_[i] % nx, cy = cell_of_[i] / nx;
    std::size_t cols[3];
    std::size_t ncols = 0;
    for (std::size_t d = 0; d < 3; ++d) {
      const std::size_t c = (cx + nx - 1 + d) % nx;  // columns cx-1, cx, cx+1 (periodic)
      bool seen = false;
      for (std::size_t k = 0; k < ncols; ++k) seen = seen || cols[k] == c;
      if (!seen) cols[ncols++] = c;
    }
    row_.clear();
    for (std::size_t ry = (cy == 0 ? 0 : cy - 1); ry <= std::min(ny - 1, cy + 1); ++ry) {
      for (std::size_t k = 0; k < ncols; ++k) {
        const std::size_t cell = ry * nx + cols[k];
        for (std::uint32_t m = cell_start_[cell]; m < cell_start_[cell + 1]; ++m) {
          const std::uint32_t j = cell_members_[m];
          if (j <= i || (s.fixed[i] && s.fixed[j])) continue;
          // Periodic image: the separation used until the next build is raw + shift.
          const double raw = x[j] - x[i];
          const double shift = raw > half_w ? -box.width : (raw < -half_w ? box.width : 0.0);
          const double dx = raw + shift;
          const double dy = y[j] - y[i];
          const double cut = s.radius[i] + s.radius[j] + skin_;
          if (dx * dx + dy * dy < cut * cut) row_.push_back({j, shift});
        }
      }
    }
    std::sort(row_.begin(), row_.end(),
              [](const Candidate& a, const Candidate& b) { return a.j < b.j; });
    for (const Candidate& c : row_) {
      ContactRecord r;
      r.i = std::uint32_t(i);
      r.j = c.j;
      r.shift = c.shift;
      fresh_.push_back(r);
    }
  }

  // Ordered merge: pairs present before keep their history and damping coefficient.
  merged_.clear();
  std::size_t k = 0;
  for (ContactRecord r : fresh_) {
    while (k < pairs_.size() &&
           (pairs_[k].i < r.i || (pairs_[k].i == r.i && pairs_[k].j < r.j))) {
      if (pairs_[k].touching)
        throw Error::internal("blow-up: a touching pair left the neighbour list (a disc moved more than skin/2 in one step)",
                              {"", "pair",
                               std::to_string(pairs_[k].i) + "," + std::to_string(pairs_[k].j),
                               ""});
      ++k;
    }
    if (k < pairs_.size() && pairs_[k].i == r.i && pairs_[k].j == r.j) {
      const ContactRecord& old = pairs_[k];
      r.damping = old.damping;
      r.xi = old.xi;
      r.vt_previous = old.vt_previous;
      r.touching = old.touching;
      r.sliding = old.sliding;
      ++k;
    } else {
      r.damping = damping_coefficient(
          p, effective_mass(s.mass[r.i], s.fixed[r.i], s.mass[r.j], s.fixed[r.j]));
    }
    merged_.push_back(r);
  }
  for (; k < pairs_.size(); ++k)
    if (pairs_[k].touching)
      throw Error::internal("blow-up: a touching pair left the neighbour list (a disc moved more than skin/2 in one step)",
                            {"", "pair",
                             std::to_string(pairs_[k].i) + "," + std::to_string(pairs_[k].j),
                             ""});
  pairs_.swap(merged_);

  x_ref_.assign(s.x[0].begin(), s.x[0].end());
  y_ref_.assign(s.y[0].begin(), s.y[0].end());
}

void NeighborList::restore(std::vector<ContactRecord> pairs, std::vector<double> x_ref,
                           std::vector<double> y_ref, std::size_t rebuilds) {
  pairs_ = std::move(pairs);
  x_ref_ = std::move(x_ref);
  y_ref_ = std::move(y_ref);
  rebuilds_ = rebuilds;
}

}  // namespace gsr::dem
