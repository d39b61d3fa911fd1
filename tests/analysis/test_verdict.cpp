// Three-valued verdicts (analysis/verdict.hpp) on constructed cases.
#include <doctest/doctest.h>

#include <cmath>

#include "analysis/verdict.hpp"

using gsr::analysis::compare;
using gsr::analysis::Estimate;
using gsr::analysis::Verdict;

TEST_CASE("verdict: consistent with the claim only agrees") {
  const auto c = compare(Estimate{.value = 1.09, .error = 0.02}, 1.1, 0.0, 1.0, 0.0);
  CHECK(c.verdict == Verdict::agrees);
  CHECK(c.errors_to_claim == doctest::Approx(-0.5));
  CHECK(c.errors_to_alternative == doctest::Approx(4.5));
}

TEST_CASE("verdict: consistent with both is undecided") {
  // The report's case: 1.033 +- 0.043 is within 2 errors of 1 and of 1.1.
  const auto c = compare(Estimate{.value = 1.033, .error = 0.043}, 1.1, 0.0, 1.0, 0.0);
  CHECK(c.verdict == Verdict::undecided);
  CHECK(c.errors_to_claim == doctest::Approx(-1.6));
  CHECK(c.errors_to_alternative == doctest::Approx(0.8));
}

TEST_CASE("verdict: beyond 2 errors of the claim disagrees, whatever the alternative") {
  CHECK(compare(Estimate{.value = 1.0, .error = 0.02}, 1.1, 0.0, 1.0, 0.0).verdict == Verdict::disagrees);
  CHECK(compare(Estimate{.value = 1.3, .error = 0.02}, 1.1, 0.0, 1.0, 0.0).verdict == Verdict::disagrees);
}

TEST_CASE("verdict: the claim's own error combines in quadrature; the printed distance decides") {
  // 3.584 +- 0.006 against the paper's 3.517(8): 6.7 combined errors.
  const auto c = compare(Estimate{.value = 3.584, .error = 0.006}, 3.517, 0.008, 3.39, 0.01);
  CHECK(c.verdict == Verdict::disagrees);
  CHECK(c.errors_to_claim == doctest::Approx(6.7));
  // Exactly 2.0 as printed is still consistent: 1.04 +- 0.03 against 1.1 is -2.0.
  CHECK(compare(Estimate{.value = 1.04, .error = 0.03}, 1.1, 0.0, 1.0, 0.0).verdict == Verdict::undecided);
}

TEST_CASE("verdict: no error bar is undecided, and says so") {
  const auto c = compare(Estimate{.value = 1.1, .error = std::nan("")}, 1.1, 0.0, 1.0, 0.0);
  CHECK(c.verdict == Verdict::undecided);
  CHECK(gsr::analysis::comparison_text(c, "1.1", "1") == "undecided (no error bar)");
  CHECK(compare(Estimate{.value = 1.1, .error = 0.0}, 1.1, 0.0, 1.0, 0.0).verdict == Verdict::undecided);
}

TEST_CASE("verdict: the text names the verdict and both distances") {
  const auto c = compare(Estimate{.value = 1.09, .error = 0.02}, 1.1, 0.0, 1.0, 0.0);
  CHECK(gsr::analysis::comparison_text(c, "1.1", "1") == "agrees (-0.5 errors from 1.1, +4.5 from 1)");
}
