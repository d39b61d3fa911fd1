// Three-valued verdicts for a measured number against a claim (docs/error-calibration.md):
// the claim is told apart from an alternative it is compared with (for a ratio GG / RL,
// 1: no difference; for a preparation's number, the other preparation's value in the
// paper). Within 2 combined errors of a value is "consistent with" it:
//   agrees     consistent with the claim, not with the alternative;
//   undecided  consistent with both (the errors cannot tell them apart), or no error;
//   disagrees  not consistent with the claim.
#pragma once

#include <string>

#include "analysis/uncertainty.hpp"

namespace gsr::analysis {

enum class Verdict { agrees, undecided, disagrees };

struct Comparison {
  Verdict verdict = Verdict::undecided;
  double errors_to_claim = 0.0;        // (value - claim) / combined error, signed
  double errors_to_alternative = 0.0;  // (value - alternative) / combined error
};

// `claim_error` and `alternative_error` (0 when exact) combine with the estimate's error
// in quadrature. The distances are rounded to 0.1 before they are judged, so a verdict
// agrees with the distances printed beside it.
Comparison compare(const Estimate& measured, double claim, double claim_error, double alternative,
                   double alternative_error);

// "agrees", "undecided", "disagrees".
const char* verdict_name(Verdict v);

// "agrees with 1.1 (+0.3 errors); 1: +2.6 errors": a verdict and both distances in words.
std::string comparison_text(const Comparison& c, const std::string& claim, const std::string& alternative);

// Whether a fit's chi^2 rejects its model: chi2 / dof above `threshold`, the largest value
// the injection experiment gives for the right model (docs/error-calibration.md).
bool model_rejected(double chi2_per_dof, double threshold);

// The threshold of the report: the largest 99th percentile of chi2 / dof that the right
// model gives over the cases of the injection experiment (docs/error-calibration.md),
// rounded up to a half. The error bars weighting chi2 come from as few as 8 samples, so
// the right model's chi2 / dof has a long tail.
inline constexpr double kChi2PerDofRejected = 4.5;

}  // namespace gsr::analysis
