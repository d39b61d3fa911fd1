// The one way this project states the uncertainty of a number computed from samples
// (docs/error-calibration.md). The sample (one packing) is the independent unit:
//  - a number computed from the samples (a fit, a peak of the mean profile, a ratio of
//    two preparations' numbers) is recomputed on bootstrap draws of the samples: the
//    quantity itself (a ratio as a ratio, a position as a position, a fit with the error
//    bars it is weighted by recomputed from the draw, bootstrap.hpp), and
//      error = standard deviation of the replicates,
//      bias  = mean of the replicates - the number on all samples (reported, not subtracted);
//  - a plain mean over samples has the exact standard error s / sqrt(n), times
//    sqrt((n - 1) / (n - 3)) so that its pull (Student's t with n - 1 degrees of freedom)
//    has standard deviation 1;
//  - a raw peak (height or position of a maximum of the mean profile, profile_peaks.hpp)
//    takes its bootstrap spread times bootstrap_student_factor, a mean's factor, which
//    its calibration requires.
// The injection experiment (error_calibration.hpp, rerun by bench/error_calibration)
// measured the bootstrap's pull standard deviation at 8 and 24 samples; below 4 samples no
// error is calibrated and every error is NaN.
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

// sqrt((n - 1) / (n - 3)), the factor of a mean's s / sqrt(n); NaN below 4 samples.
double mean_error_factor(std::size_t samples);

// sqrt(n / (n - 3)): the bootstrap's standard deviation of a mean, s sqrt((n - 1) / n) / sqrt(n),
// times this is the mean's calibrated error above. The raw peaks' bootstrap replicates are
// widened by it about their mean (their pull sd is up to 1.5 without it at 8 samples,
// docs/error-calibration.md); NaN below 4 samples.
double bootstrap_student_factor(std::size_t samples);

// Each replicate moved away from the replicates' mean by `factor` (the spread times factor).
void widen_replicates(std::vector<double>& replicates, double factor);

// `replicates`: the number on each bootstrap draw of `samples` samples. Without replicates
// (no bootstrap asked for) the error is 0; fewer than 4 samples give no error (NaN).
Estimate estimate_from_replicates(double value, const std::vector<double>& replicates, std::size_t samples);

// The estimate of a / b for two independent sets of samples (two preparations), from
// paired replicates: replicate k of the ratio is a_k / b_k (the draws are independent, so
// any pairing is a draw of the pair). `samples` of the result: the smaller set's.
Estimate ratio_estimate(double a, const std::vector<double>& a_replicates, std::size_t a_samples, double b,
                        const std::vector<double>& b_replicates, std::size_t b_samples);

}  // namespace gsr::analysis
