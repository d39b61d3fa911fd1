// The paper's bottom stress profile (Atman et al. 2005, eq. for sigma_az):
//   sigma_az(x) = 1/(N F0 l) * sum over overloads and over the bottom grains whose
//                 horizontal distance xi from the load point lies in (x - l/2, x + l/2)
//                 of F_a(xi),
// F the change of the force the grains exert on the bottom grain. Sign convention of
// elastic_layer.hpp: sigma_zz = downward component (compression positive), sigma_xz = x
// component, so that integral sigma_zz dx = F0 cos(theta), integral sigma_xz dx = F0 sin(theta).
// Distances are periodic (the box repeats with width W): the grid stays within |x| <= W/2.
#pragma once

#include <cstddef>
#include <vector>

namespace gsr::analysis {

// The responses of one sample: per overload (row) and bottom grain (column) the offset
// xi from the load point in [-W/2, W/2) and the force change (dF_x, dF_y, y upward).
struct SampleResponses {
  std::size_t overloads = 0, bottom_grains = 0;
  std::vector<double> offset, dfx, dfy;  // row-major [overload][bottom grain]
  double force = 0.0;                    // F0 of these overloads
  double width = 0.0;
};

struct Profile {
  std::vector<double> x;                 // grid
  std::vector<double> sigma_zz, sigma_xz;  // mean over all overloads, normalised by F0
  std::vector<double> se_overloads_zz, se_overloads_xz;  // standard error over overloads
  std::vector<double> se_samples_zz, se_samples_xz;      // over the per-sample means
  std::vector<std::vector<double>> sample_zz, sample_xz; // per-sample means
  std::vector<std::size_t> sample_overloads;
  std::vector<std::size_t> sample_index;  // of each per-sample mean: its place in the input (samples without overloads are left out)
  std::size_t overloads = 0;
};

// One overload's profile on the grid (already divided by F0 and l).
void overload_profile(const double* offset, const double* dfx, const double* dfy, std::size_t bottom_grains,
                      double force, double width, double window, const std::vector<double>& grid,
                      std::vector<double>& zz, std::vector<double>& xz);

// The grid x_k = k step for |x_k| <= x_max (symmetric, includes 0).
std::vector<double> symmetric_grid(double x_max, double step);

// Averages over every overload of every sample; samples with no overload are skipped.
Profile coarse_grain(const std::vector<SampleResponses>& samples, double window, const std::vector<double>& grid);

}  // namespace gsr::analysis
