// The one way this project states the uncertainty of a number computed from samples
// (docs/error-calibration.md). The sample (one packing) is the independent unit: the
// number is recomputed on bootstrap draws of the samples (the quantity itself: a ratio as
// a ratio, a peak position as a position), and
//   error = small_sample_factor(n) * (standard deviation of the replicates),
//   bias  = mean of the replicates - the number on all samples.
// The factor is what the injection experiment of error_calibration.hpp measured the
// plain bootstrap to miss at n samples; the experiment is rerun by bench/error_calibration.
#pragma once

#include <cstddef>
#include <vector>

namespace gsr::analysis {

struct Estimate {
  double value = 0.0;  // on all samples
  double error = 0.0;  // calibrated standard error; NaN when no draw was possible
  double bias = 0.0;   // bootstrap estimate of the bias of `value` (not subtracted)
  std::size_t samples = 0;
};

// The factor by which the plain bootstrap standard deviation over n samples is multiplied.
double small_sample_factor(std::size_t samples);

// `replicates`: the number on each bootstrap draw of `samples` samples. Without replicates
// (no bootstrap asked for) the error is 0; fewer than 2 samples give no error (NaN).
Estimate estimate_from_replicates(double value, const std::vector<double>& replicates, std::size_t samples);

// The estimate of a / b for two independent sets of samples (two preparations), from
// paired replicates: replicate k of the ratio is a_k / b_k (the draws are independent, so
// any pairing is a draw of the pair). The factor is that of the smaller set.
Estimate ratio_estimate(double a, const std::vector<double>& a_replicates, std::size_t a_samples, double b,
                        const std::vector<double>& b_replicates, std::size_t b_samples);

}  // namespace gsr::analysis
