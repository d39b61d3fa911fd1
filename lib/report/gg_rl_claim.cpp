#include "report/gg_rl_claim.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

namespace gsr::report {

namespace {

using analysis::Estimate;
using analysis::PeakEstimates;

constexpr double kClaimedRatio = 1.1;  // "typically 10 % larger"; the paper gives no error

const char* estimator_words(const std::string& e) {
  return e == "raw" ? "raw maximum of the mean profile" : "maximum of the orthotropic fit's curve";
}

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char s[160];
  std::snprintf(s, sizeof s, f, a, b, c);
  return s;
}

// GG / RL of peak number q, resampled as a ratio (independent draws of the two sets).
Estimate ratio_of(const PeakEstimates& gg, const PeakEstimates& rl, std::size_t q) {
  return analysis::ratio_estimate(gg.numbers[q].value, gg.replicates[q], gg.numbers[q].samples, rl.numbers[q].value,
                                  rl.replicates[q], rl.numbers[q].samples);
}

std::string with_error(const Estimate& e, const char* spec = "%.3f +- %.3f") {
  if (!std::isfinite(e.error)) return fmt("%.3f", e.value) + " (no error: fewer than 4 samples)";
  return fmt(spec, e.value, e.error);
}

const PeakEstimates* find(const PeaksByDirection& p, const std::string& estimator, const std::string& dir) {
  const auto e = p.find(estimator);
  if (e == p.end()) return nullptr;
  const auto d = e->second.find(dir);
  return d == e->second.end() ? nullptr : &d->second;
}

}  // namespace

std::string conclusion(const std::vector<ClaimVerdict>& verdicts) {
  int agrees = 0, disagrees = 0, n = 0;
  for (const ClaimVerdict& v : verdicts) {
    if (!v.not_judged.empty()) continue;
    ++n;
    agrees += v.comparison.verdict == analysis::Verdict::agrees;
    disagrees += v.comparison.verdict == analysis::Verdict::disagrees;
  }
  if (n == 0) return "is not judged: no verdict rests on a model that is not rejected.";
  if (agrees == n) return "is reproduced: every verdict judged agrees with 1.1 and not with 1.";
  if (disagrees == n) return "is not reproduced: every verdict judged excludes 1.1.";
  if (agrees + disagrees == 0)
    return "is undecided: every verdict judged is consistent with 1.1 and with 1 alike; more samples would be "
           "needed to tell them apart.";
  return fmt("is not settled by these samples: of %g verdicts, %g agree, %g disagree", double(n), double(agrees),
             double(disagrees)) +
         fmt(" and %g are undecided.", double(n - agrees - disagrees));
}

std::vector<ClaimVerdict> shear_claim_verdicts(const PeaksByDirection& gg, const PeaksByDirection& rl,
                                               const std::vector<std::string>& paper_directions) {
  std::vector<ClaimVerdict> out;
  for (const std::string& dir : paper_directions)
    for (const std::string estimator : {"raw", "orthotropic"}) {
      const PeakEstimates* g = find(gg, estimator, dir);
      const PeakEstimates* r = find(rl, estimator, dir);
      if (!g || !r) continue;
      const Estimate ratio = ratio_of(*g, *r, 0);
      std::string not_judged;
      for (const auto& [prep, p] : {std::pair{"GG", g}, {"RL", r}})
        if (analysis::model_rejected(p->model_chi2_per_dof, analysis::kChi2PerDofRejected))
          not_judged += (not_judged.empty() ? "" : "; ") + std::string(prep) +
                        fmt("'s orthotropic fit is rejected (chi2/dof %.2f)", p->model_chi2_per_dof);
      out.push_back({dir, estimator, ratio, analysis::compare(ratio, kClaimedRatio, 0.0, 1.0, 0.0), not_judged});
    }
  return out;
}

std::string gg_rl_claim_section(const PeaksByDirection& gg, const PeaksByDirection& rl,
                                const std::vector<std::string>& paper_directions) {
  const std::vector<ClaimVerdict> verdicts = shear_claim_verdicts(gg, rl, paper_directions);
  if (verdicts.empty()) return "";
  std::string s =
      "\n## The paper's GG / RL claim\n\n\"The amplitude of the shear maximum is typically 10 % larger in the more "
      "anisotropic case (GG)\" (Atman et al. 2005). The ratio GG / RL of the largest |h sigma_xz / F0| by two "
      "estimators, each resampled as a ratio (bootstrap over the samples of each preparation); the error is the "
      "calibrated one, the bias the bootstrap's (not subtracted; docs/error-calibration.md). Verdict: against the "
      "claim 1.1 and the alternative 1 (no difference), each within 2 errors or not: agrees (1.1 and not 1), "
      "undecided (both), disagrees (not 1.1).\n\n"
      "| direction | estimator | GG / RL | bias | verdict |\n|---|---|---|---|---|\n";
  for (const ClaimVerdict& v : verdicts)
    s += "| " + v.direction + " | " + estimator_words(v.estimator) + " | " + with_error(v.ratio) + " | " +
         fmt("%+.3f", v.ratio.bias) + " | " +
         (v.not_judged.empty() ? analysis::comparison_text(v.comparison, "1.1", "1")
                               : "not judged: " + v.not_judged + "; " + analysis::comparison_text(v.comparison, "1.1", "1") +
                                     " on that model") +
         " |\n";

  // The other peak numbers by both estimators, and the estimators' difference.
  s += "\nThe other peak numbers, GG / RL, same method (positions x / h of the maxima; no claim of the paper to "
       "judge them by, except \"distinct but close\" for sigma_zz):\n\n"
       "| direction | estimator | sigma_xz maximum at x / h, GG / RL | sigma_zz maximum, GG / RL | "
       "its x / h, GG - RL |\n|---|---|---|---|---|\n";
  std::string differences;
  for (const std::string& dir : paper_directions)
    for (const std::string estimator : {"raw", "orthotropic"}) {
      const PeakEstimates* g = find(gg, estimator, dir);
      const PeakEstimates* r = find(rl, estimator, dir);
      if (!g || !r) continue;
      // A position near 0 makes a ratio meaningless: the sigma_zz maximum's shift is a difference.
      std::vector<double> shift;
      for (std::size_t k = 0; k < std::min(g->replicates[3].size(), r->replicates[3].size()); ++k)
        shift.push_back(g->replicates[3][k] - r->replicates[3][k]);
      const Estimate zz_shift = analysis::estimate_from_replicates(
          g->numbers[3].value - r->numbers[3].value, shift,
          std::min(g->numbers[3].samples, r->numbers[3].samples));
      s += "| " + dir + " | " + estimator_words(estimator) + " | " + with_error(ratio_of(*g, *r, 1)) + " | " +
           with_error(ratio_of(*g, *r, 2)) + " | " + with_error(zz_shift, "%+.3f +- %.3f") + " |\n";
    }
  for (const std::string& dir : paper_directions) {
    const PeakEstimates *graw = find(gg, "raw", dir), *rraw = find(rl, "raw", dir);
    const PeakEstimates *gfit = find(gg, "orthotropic", dir), *rfit = find(rl, "orthotropic", dir);
    if (!graw || !rraw || !gfit || !rfit) continue;
    // Both estimators on the same draws: the difference of the two ratios, draw by draw.
    std::vector<double> d;
    const std::size_t n = std::min({graw->replicates[0].size(), rraw->replicates[0].size(),
                                    gfit->replicates[0].size(), rfit->replicates[0].size()});
    for (std::size_t k = 0; k < n; ++k)
      d.push_back(graw->replicates[0][k] / rraw->replicates[0][k] - gfit->replicates[0][k] / rfit->replicates[0][k]);
    const Estimate raw = ratio_of(*graw, *rraw, 0), fit = ratio_of(*gfit, *rfit, 0);
    const Estimate diff = analysis::estimate_from_replicates(raw.value - fit.value, d, raw.samples);
    const double z = std::round(10.0 * diff.value / diff.error) / 10.0;
    differences += "- " + dir + ": raw - fitted = " + with_error(diff, "%+.3f +- %.3f") +
                   (!std::isfinite(z) ? std::string(": no error") : fmt(" (%+.1f errors): ", z) +
                   (std::fabs(z) > 2.0 ? "the estimators disagree; the fitted curve smooths over what the mean profile "
                                         "shows, or the fitted model misses the peak"
                                       : "the estimators agree")) + ".\n";
  }
  if (!differences.empty()) s += "\nThe two estimators of the shear-maximum ratio, compared on the same draws:\n\n" + differences;

  int unjudged = 0;
  for (const ClaimVerdict& v : verdicts) unjudged += !v.not_judged.empty();
  s += "\nSo the paper's 10 % " + conclusion(verdicts) +
       (unjudged > 0 ? fmt(" (%g verdicts on a rejected model are not counted.)", double(unjudged)) : std::string()) + "\n";
  return s;
}

std::string headline_line(const std::vector<ClaimVerdict>& verdicts) {
  if (verdicts.empty()) return "";
  std::string text;
  for (const ClaimVerdict& v : verdicts)
    text += "GG / RL shear maximum, " + v.direction + ", " + estimator_words(v.estimator) + ": " + with_error(v.ratio) +
            "; " + (v.not_judged.empty() ? "" : "not judged (" + v.not_judged + "): ") +
            analysis::comparison_text(v.comparison, "1.1", "1") + "\n";
  return text + "So the paper's 10 % (GG / RL = 1.1) " + conclusion(verdicts);
}

}  // namespace gsr::report
