// The report's section on the paper's GG / RL claim ("the amplitude of the shear maximum
// is typically 10 % larger in the more anisotropic case (GG)"): per load direction of the
// paper and per estimator (profile_peaks.hpp: raw maximum of the mean profile, maximum of
// the orthotropic fit's curve) the ratio GG / RL resampled as a ratio, its calibrated error
// and bias, and a three-valued verdict against 1.1 (the claim) and 1 (no difference); the
// same ratios for the peak positions and the sigma_zz maximum, and where the two
// estimators disagree.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "analysis/preparation_fits.hpp"
#include "analysis/verdict.hpp"

namespace gsr::report {

// Per estimator ("raw", "orthotropic"), then direction key ("0 deg"): one preparation's peaks.
using PeaksByDirection = std::map<std::string, std::map<std::string, analysis::PeakEstimates>>;

struct ClaimVerdict {
  std::string direction, estimator;
  analysis::Estimate ratio;
  analysis::Comparison comparison;
  // Empty, or why the verdict is not counted: the fitted estimator of a preparation whose
  // orthotropic fit rejects its model (analysis::kChi2PerDofRejected).
  std::string not_judged;
};

// The verdicts on the shear-maximum ratio at the directions both preparations have among
// `paper_directions`, each estimator.
std::vector<ClaimVerdict> shear_claim_verdicts(const PeaksByDirection& gg, const PeaksByDirection& rl,
                                               const std::vector<std::string>& paper_directions);

// The section's Markdown (heading included); "" when there is nothing to compare.
std::string gg_rl_claim_section(const PeaksByDirection& gg, const PeaksByDirection& rl,
                                const std::vector<std::string>& paper_directions);

// What the judged verdicts say together: "is reproduced: ...", "is undecided: ...", ...
std::string conclusion(const std::vector<ClaimVerdict>& verdicts);

// The end of `make figure9`: one line per verdict (direction and estimator: the ratio, its
// error and verdict), then the conclusion; "" without verdicts.
std::string headline_line(const std::vector<ClaimVerdict>& verdicts);

}  // namespace gsr::report
