#include "analysis/coarse_grain.hpp"

#include <cmath>

namespace gsr::analysis {

namespace {

// Periodic separation brought into [-W/2, W/2).
double wrap(double d, double width) {
  d = std::fmod(d, width);
  if (d < -0.5 * width) d += width;
  if (d >= 0.5 * width) d -= width;
  return d;
}

// Mean and standard error of the mean of rows of values, column by column.
void mean_and_se(const std::vector<std::vector<double>>& rows, std::vector<double>& mean, std::vector<double>& se) {
  const std::size_t n = rows.size(), m = rows.empty() ? 0 : rows[0].size();
  mean.assign(m, 0.0);
  se.assign(m, 0.0);
  if (n == 0) return;
  for (const auto& r : rows)
    for (std::size_t k = 0; k < m; ++k) mean[k] += r[k];
  for (double& v : mean) v /= static_cast<double>(n);
  if (n < 2) return;
  for (const auto& r : rows)
    for (std::size_t k = 0; k < m; ++k) se[k] += (r[k] - mean[k]) * (r[k] - mean[k]);
  for (double& v : se) v = std::sqrt(v / static_cast<double>(n - 1) / static_cast<double>(n));
}

}  // namespace

std::vector<double> symmetric_grid(double x_max, double step) {
  const auto half = static_cast<long>(std::floor(x_max / step + 1e-9));
  std::vector<double> grid;
  for (long k = -half; k <= half; ++k) grid.push_back(static_cast<double>(k) * step);
  return grid;
}

void overload_profile(const double* offset, const double* dfx, const double* dfy, std::size_t bottom_grains,
                      double force, double width, double window, const std::vector<double>& grid,
                      std::vector<double>& zz, std::vector<double>& xz) {
  zz.assign(grid.size(), 0.0);
  xz.assign(grid.size(), 0.0);
  const double scale = 1.0 / (force * window);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    double sz = 0.0, sx = 0.0;
    for (std::size_t b = 0; b < bottom_grains; ++b)
      if (std::fabs(wrap(offset[b] - grid[k], width)) < 0.5 * window) {
        sz -= dfy[b];  // downward force on the bottom, compression positive
        sx += dfx[b];
      }
    zz[k] = sz * scale;
    xz[k] = sx * scale;
  }
}

Profile coarse_grain(const std::vector<SampleResponses>& samples, double window, const std::vector<double>& grid) {
  Profile p;
  p.x = grid;
  std::vector<std::vector<double>> all_zz, all_xz;
  std::vector<double> zz, xz;
  for (std::size_t index = 0; index < samples.size(); ++index) {
    const SampleResponses& s = samples[index];
    if (s.overloads == 0) continue;
    std::vector<std::vector<double>> own_zz, own_xz;
    for (std::size_t o = 0; o < s.overloads; ++o) {
      const std::size_t row = o * s.bottom_grains;
      overload_profile(&s.offset[row], &s.dfx[row], &s.dfy[row], s.bottom_grains, s.force, s.width, window, grid, zz,
                       xz);
      own_zz.push_back(zz);
      own_xz.push_back(xz);
      all_zz.push_back(zz);
      all_xz.push_back(xz);
    }
    std::vector<double> mean, se;
    mean_and_se(own_zz, mean, se);
    p.sample_zz.push_back(mean);
    mean_and_se(own_xz, mean, se);
    p.sample_xz.push_back(mean);
    p.sample_overloads.push_back(s.overloads);
    p.sample_index.push_back(index);
  }
  p.overloads = all_zz.size();
  mean_and_se(all_zz, p.sigma_zz, p.se_overloads_zz);
  mean_and_se(all_xz, p.sigma_xz, p.se_overloads_xz);
  std::vector<double> unused;
  mean_and_se(p.sample_zz, unused, p.se_samples_zz);
  mean_and_se(p.sample_xz, unused, p.se_samples_xz);
  return p;
}

}  // namespace gsr::analysis
