// The one way this project states the uncertainty of a number computed from samples
// (docs/error-calibration.md). The sample (one packing) is the independent unit: the
// number is recomputed on bootstrap draws of the samples (the quantity itself: a ratio as
// a ratio, a peak position as a position, a fit with the error bars it is weighted by
// recomputed from the draw), and
//   error = small_sample_factor(n, kind) * (standard deviation of the replicates),
//   bias  = mean of the replicates - the number on all samples.
// The factors are what the injection experiment (error_calibration.hpp, rerun by
// bench/error_calibration) measured: a weighted fit bootstrapped with its weights redrawn
// needs none (pull sd 0.94-1.01 at 8 and 24 samples); any other statistic (a mean, the
// maximum of a mean profile, their ratios) has the plain bootstrap's small-sample deficit,
// which sqrt(n / (n - 3)) removes (for a mean it makes the error Student's t spread).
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

// What kind of number the replicates are of (it sets the factor).
enum class Statistic {
  weighted_fit,  // a fit weighted by the samples' own error bars, redrawn on every draw
  plain,         // a mean, a maximum of a mean profile, a ratio or difference of such
};

// The factor by which the bootstrap standard deviation over n samples is multiplied: 1 for
// a weighted fit, sqrt(n / (n - 3)) otherwise; NaN below 4 samples (no calibrated error).
double small_sample_factor(std::size_t samples, Statistic kind = Statistic::plain);

// `replicates`: the number on each bootstrap draw of `samples` samples. Without replicates
// (no bootstrap asked for) the error is 0; fewer than 4 samples give no error (NaN).
Estimate estimate_from_replicates(double value, const std::vector<double>& replicates, std::size_t samples,
                                  Statistic kind = Statistic::plain);

// The estimate of a / b for two independent sets of samples (two preparations), from
// paired replicates: replicate k of the ratio is a_k / b_k (the draws are independent, so
// any pairing is a draw of the pair). The factor is that of the smaller set.
Estimate ratio_estimate(double a, const std::vector<double>& a_replicates, std::size_t a_samples, double b,
                        const std::vector<double>& b_replicates, std::size_t b_samples,
                        Statistic kind = Statistic::plain);

}  // namespace gsr::analysis
