// The injection experiment of bench/error_calibration, small: synthetic profiles from the
// theory at known constants plus noise with the covariance of the `paper` run's rain-like
// sample rows (tests/data/paper-rain-like/, the artifacts golden/paper pins), fitted with
// the calibrated bootstrap of elastic-fit. docs/error-calibration.md has the full table.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "formats/schemas.hpp"
#include "analysis/bootstrap.hpp"
#include "analysis/elastic_fit.hpp"
#include "analysis/error_calibration.hpp"
#include "analysis/uncertainty.hpp"
#include "artifact/reader.hpp"
#include "core/rng.hpp"
#include "formats/profile_artifact.hpp"

using namespace gsr;
using namespace gsr::analysis;

namespace {

const std::string kData = std::string(GSR_TEST_DATA_DIR) + "/paper-rain-like/";

std::vector<SampledProfile> paper_rows() {
  return {read_profile_for_fit(kData + "profile-0deg.h5").sampled, read_profile_for_fit(kData + "profile-45deg.h5").sampled};
}

// The line of golden/paper/CONTENT_SHA256 for `name`, or "".
std::string golden_content(const std::string& name) {
  std::ifstream in(std::string(GSR_SOURCE_DIR) + "/golden/paper/CONTENT_SHA256");
  std::string line;
  while (std::getline(in, line))
    if (line.ends_with("./rain-like/" + name)) return line.substr(0, 64);
  return "";
}

}  // namespace

TEST_CASE("error calibration: the noise rows are the paper run's own artifacts") {
  for (const std::string name : {"profile-0deg.h5", "profile-45deg.h5"}) {
    const auto a = gsr::formats::open(kData + name, artifact::kProfileType);
    CHECK(a.content_sha256() == golden_content(name));
  }
}

TEST_CASE("error calibration: the synthetic samples have the real covariance") {
  const NoiseModel noise = noise_model(paper_rows());
  REQUIRE(noise.samples() == 8);
  const TheoryProfiles truth = isotropic_theory(noise, 0.28);
  RandomStream rng(3);
  // 4000 synthetic samples: each point's variance is the real rows' to about 2 %.
  const auto synthetic = synthetic_profiles(noise, truth, 4000, rng);
  const std::size_t i = noise.geometry[0].x.size() / 2 + 5;
  double real = 0.0;
  for (const auto& r : noise.residual_xz[0]) real += r[i] * r[i] / 7.0;
  const double se = synthetic[0].profile.se_xz[i];
  CHECK(se * se * 4000.0 == doctest::Approx(real).epsilon(0.1));
  CHECK(synthetic[0].profile.xz[i] == doctest::Approx(truth.xz[0][i]).epsilon(0.05));
}

TEST_CASE("error calibration: nu of 8 samples, 2 directions: pull sd about 1 with the weights redrawn") {
  const NoiseModel noise = noise_model(paper_rows());
  const TheoryProfiles truth = isotropic_theory(noise, 0.28);
  const auto fit = [](const std::vector<MeasuredProfile>& d) { return std::vector<double>{fit_nu(d, 0.0, 0.49).nu}; };
  std::vector<double> fitted, calibrated, plain;
  for (int r = 0; r < 60; ++r) {
    RandomStream noise_rng(derive_seed(11, {"test", std::to_string(r), "noise"}));
    RandomStream boot_rng(derive_seed(11, {"test", std::to_string(r), "bootstrap"}));
    const auto synthetic = synthetic_profiles(noise, truth, 8, noise_rng);
    std::vector<MeasuredProfile> data;
    for (const auto& s : synthetic) data.push_back(s.profile);
    const double nu = fit(data)[0];
    RandomStream kept_rng(derive_seed(11, {"test", std::to_string(r), "bootstrap"}));
    const Replicates redrawn = bootstrap_replicates(synthetic, 80, boot_rng, 1, fit, true);
    const Replicates kept = bootstrap_replicates(synthetic, 80, kept_rng, 1, fit, false);
    fitted.push_back(nu);
    calibrated.push_back(estimate_from_replicates(nu, redrawn[0], 8).error);
    plain.push_back(replicate_sd(kept[0]));
  }
  const PullSummary c = summarize_pulls(fitted, calibrated, 0.28);
  const PullSummary p = summarize_pulls(fitted, plain, 0.28);
  MESSAGE("pull sd: calibrated " << c.pull_sd << " +- " << c.pull_sd_se << ", error bars kept " << p.pull_sd
                                 << "; bias " << c.bias_in_errors << " errors");
  REQUIRE(c.realisations == 60);
  // 60 realisations: the pull sd is known to about 0.1-0.2 (heavy tails); the full table
  // (150 realisations per case) is within 0.85-1.15.
  CHECK(c.pull_sd > 0.7);
  CHECK(c.pull_sd < 1.35);
  CHECK(std::fabs(c.bias_in_errors) < 0.5);
  // Keeping the error bars (the fit's weights) fixed over the draws understates the error
  // (pull sd 1.8 in the full table).
  CHECK(p.pull_sd > 1.3);
}
