#include "analysis/verdict.hpp"

#include <cmath>
#include <cstdio>

namespace gsr::analysis {

Comparison compare(const Estimate& measured, double claim, double claim_error, double alternative,
                   double alternative_error) {
  Comparison c;
  const double to_claim = std::sqrt(measured.error * measured.error + claim_error * claim_error);
  const double to_alternative = std::sqrt(measured.error * measured.error + alternative_error * alternative_error);
  if (!(to_claim > 0.0) || !(to_alternative > 0.0) || !std::isfinite(to_claim) || !std::isfinite(to_alternative) ||
      !std::isfinite(measured.value)) {
    c.errors_to_claim = c.errors_to_alternative = std::nan("");
    return c;  // undecided: no error to judge with
  }
  c.errors_to_claim = std::round(10.0 * (measured.value - claim) / to_claim) / 10.0;
  c.errors_to_alternative = std::round(10.0 * (measured.value - alternative) / to_alternative) / 10.0;
  const bool with_claim = std::fabs(c.errors_to_claim) <= 2.0;
  const bool with_alternative = std::fabs(c.errors_to_alternative) <= 2.0;
  c.verdict = !with_claim ? Verdict::disagrees : with_alternative ? Verdict::undecided : Verdict::agrees;
  return c;
}

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::agrees: return "agrees";
    case Verdict::disagrees: return "disagrees";
    case Verdict::undecided: break;
  }
  return "undecided";
}

std::string comparison_text(const Comparison& c, const std::string& claim, const std::string& alternative) {
  if (std::isnan(c.errors_to_claim)) return "undecided (no error bar)";
  char s[200];
  std::snprintf(s, sizeof s, "%s (%+.1f errors from %s, %+.1f from %s)", verdict_name(c.verdict), c.errors_to_claim,
                claim.c_str(), c.errors_to_alternative, alternative.c_str());
  return s;
}

bool model_rejected(double chi2_per_dof, double threshold) { return chi2_per_dof > threshold; }

}  // namespace gsr::analysis
