// The report's GG / RL claim (report/gg_rl_claim.hpp) on constructed peaks.
#include <doctest/doctest.h>

#include <string>

#include "report/gg_rl_claim.hpp"

using namespace gsr;

namespace {

// One preparation's peaks at 0 deg by both estimators: shear maximum `xz` on every draw
// `xz * (1 + spread * k / 10)`, k = -10 .. 10 (mean xz, a known spread), in reverse order
// for `reversed` (so that two preparations' draws do not move together).
report::PeaksByDirection peaks(double xz, double spread, bool reversed = false) {
  report::PeaksByDirection p;
  for (const std::string estimator : {"raw", "orthotropic"}) {
    analysis::PeakEstimates e{.estimator = estimator, .direction = "0deg"};
    for (std::size_t q = 0; q < 4; ++q) {
      e.numbers[q] = {.value = q == 0 ? xz : 0.5, .samples = 8};
      for (int k = -10; k <= 10; ++k)
        e.replicates[q].push_back((q == 0 ? xz : 0.5) * (1.0 + spread * (reversed ? -k : k) / 10.0));
    }
    p[estimator]["0 deg"] = e;
  }
  return p;
}

}  // namespace

TEST_CASE("GG / RL claim: a ratio of 1.1 with a small error agrees, with a large one is undecided") {
  const auto precise = report::shear_claim_verdicts(peaks(0.33, 0.01), peaks(0.30, 0.01, true), {"0 deg"});
  REQUIRE(precise.size() == 2);
  CHECK(precise[0].estimator == "raw");
  CHECK(precise[0].ratio.value == doctest::Approx(1.1));
  CHECK(precise[0].comparison.verdict == analysis::Verdict::agrees);
  CHECK(report::conclusion(precise).rfind("is reproduced", 0) == 0);

  const auto vague = report::shear_claim_verdicts(peaks(0.33, 0.1), peaks(0.30, 0.1, true), {"0 deg"});
  CHECK(vague[0].comparison.verdict == analysis::Verdict::undecided);
  CHECK(report::conclusion(vague).rfind("is undecided", 0) == 0);
}

TEST_CASE("GG / RL claim: equal maxima with a small error disagree with 1.1; the section says so") {
  const auto v = report::shear_claim_verdicts(peaks(0.30, 0.01), peaks(0.30, 0.01, true), {"0 deg", "45 deg"});
  REQUIRE(v.size() == 2);  // 45 deg has no peaks: no verdict
  CHECK(v[1].comparison.verdict == analysis::Verdict::disagrees);
  const std::string s = report::gg_rl_claim_section(peaks(0.30, 0.01), peaks(0.30, 0.01, true), {"0 deg"});
  CHECK(s.find("| 0 deg | raw maximum of the mean profile | 1.000 +- ") != std::string::npos);
  CHECK(s.find("is not reproduced: every verdict judged excludes 1.1.") != std::string::npos);
  CHECK(report::headline_line(v).find("So the paper's 10 % (GG / RL = 1.1) is not reproduced") != std::string::npos);
}

TEST_CASE("GG / RL claim: the fitted estimator of a rejected orthotropic fit is not judged") {
  auto gg = peaks(0.33, 0.01);
  gg["orthotropic"]["0 deg"].model_chi2_per_dof = 7.07;  // above analysis::kChi2PerDofRejected
  const auto v = report::shear_claim_verdicts(gg, peaks(0.30, 0.01, true), {"0 deg"});
  REQUIRE(v.size() == 2);
  CHECK(v[0].not_judged.empty());
  CHECK(v[1].not_judged == "GG's orthotropic fit is rejected (chi2/dof 7.07)");
  CHECK(report::conclusion(v).rfind("is reproduced", 0) == 0);  // the raw verdict alone is counted
  const std::string s = report::gg_rl_claim_section(gg, peaks(0.30, 0.01, true), {"0 deg"});
  CHECK(s.find("| not judged: GG's orthotropic fit is rejected (chi2/dof 7.07); agrees") != std::string::npos);
  CHECK(s.find("(1 verdicts on a rejected model are not counted.)") != std::string::npos);
}
