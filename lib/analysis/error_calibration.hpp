// The injection experiment that calibrates the fits' error bars (docs/error-calibration.md):
// profiles computed by the project's own elastic theory at known constants, plus noise
// drawn with the covariance of real per-sample profile rows, are fitted exactly as
// elastic-fit fits (preparation_fits.hpp); the spread of (fitted - true) / stated error
// over many realisations, the "pull", has standard deviation 1 when the errors are right.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "analysis/bootstrap.hpp"
#include "analysis/orthotropic_layer.hpp"
#include "core/rng.hpp"

namespace gsr::analysis {

// The noise of real profiles: per direction its geometry (theta, h, window, period, x) and
// the residual rows of its samples (each sample's row minus the mean of the rows), the
// directions of one sample in the same order everywhere (they share the packing).
struct NoiseModel {
  std::vector<MeasuredProfile> geometry;
  std::vector<std::vector<std::vector<double>>> residual_zz, residual_xz;  // [direction][sample][point]
  std::size_t samples() const { return residual_zz.empty() ? 0 : residual_zz[0].size(); }
};

// From real profiles that all hold the same samples (throws a bad-input error otherwise).
NoiseModel noise_model(const std::vector<SampledProfile>& real);

// The theory on each direction of the model's geometry: isotropic at nu, or orthotropic.
struct TheoryProfiles {
  std::vector<std::vector<double>> zz, xz;  // [direction][point], normalised by F0
};
TheoryProfiles isotropic_theory(const NoiseModel& noise, double nu);
TheoryProfiles orthotropic_theory(const NoiseModel& noise, const OrthotropicConstants& c);

// `samples` synthetic samples: sample j's row in every direction is the theory plus
// sum_s z_js r_s / sqrt(m - 1), z_js standard normal, r_s the m real residual rows (one
// draw per sample for all its directions, so the real covariance within and between
// directions is kept). Equal weights; the profile's mean and error bars (standard error
// over samples) as coarse-grain computes them.
std::vector<SampledProfile> synthetic_profiles(const NoiseModel& noise, const TheoryProfiles& truth,
                                               std::size_t samples, RandomStream& rng);

// Pulls of one fitted number over realisations.
struct PullSummary {
  std::size_t realisations = 0;
  double bias_in_errors = 0.0;  // mean of (fitted - true) / error
  double pull_sd = 0.0;         // standard deviation of (fitted - true) / error
  double pull_sd_se = 0.0;      // its standard error, from the pulls' fourth moment
  double robust_pull = 0.0;     // half the 16-84 % range of the pulls (1 for a normal pull)
  double spread = 0.0;          // standard deviation of the fitted values
  double median_error = 0.0;    // of the stated errors
};
PullSummary summarize_pulls(const std::vector<double>& fitted, const std::vector<double>& errors, double truth);

}  // namespace gsr::analysis
