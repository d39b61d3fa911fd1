// error_calibration: the injection experiment of docs/error-calibration.md. Synthetic
// profiles from the elastic theory at known constants plus noise with the covariance of
// the real per-sample rows of --in (one preparation's profile-<dir>.h5 files), fitted as
// elastic-fit fits them; per case (model, samples, directions) the bias and the pull
// standard deviation of every fitted number for each error recipe:
//   bootstrap       the standard deviation of the bootstrap replicates, error bars kept
//   jackknife       the delete-one-sample jackknife
//   bootstrap x t   the bootstrap times sqrt(n / (n - 3)) (a mean's Student factor, applied)
//   redrawn         the bootstrap with each draw's error bars (the fit's weights) redrawn
//   redrawn x t     the same times sqrt(n / (n - 3))
// elastic-fit states "redrawn" (uncertainty.hpp); the raw peaks do not use the error bars,
// so for them "redrawn" and "bootstrap" are the same.
// Usage: error_calibration --in runs/paper/rain-like/profile-*.h5 [--realisations 150]
//        [--resamples 200] [--samples 8,24] [--directions 0,45] [--model isotropic|orthotropic|both]
//        [--seed 1]
// Prints one table row per case, recipe and number.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "analysis/bootstrap.hpp"
#include "analysis/elastic_fit.hpp"
#include "analysis/error_calibration.hpp"
#include "analysis/orthotropic_fit.hpp"
#include "analysis/profile_peaks.hpp"
#include "analysis/uncertainty.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "core/workflow.hpp"
#include "formats/profile_artifact.hpp"

using namespace gsr;
using namespace gsr::analysis;

namespace {

std::vector<double> numbers_of(const std::string& text) {
  std::vector<double> v;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t comma = text.find(',', at);
    v.push_back(std::strtod(text.substr(at, comma - at).c_str(), nullptr));
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return v;
}

struct Case {
  std::string model;  // isotropic or orthotropic
  std::size_t samples = 8;
  std::vector<double> directions;
};

// The truths of the referee's test: nu 0.28; C11/C33 0.82, C13/C33 0.33, C55/C33 0.38.
constexpr double kTrueNu = 0.28;
const OrthotropicConstants kTrueC{0.82, 0.33, 1.0, 0.38};

struct Numbers {
  std::vector<std::string> names;
  std::vector<double> truth;
  // The fitted numbers, then the fit's chi^2 / dof.
  std::function<std::vector<double>(const std::vector<MeasuredProfile>&)> fit;
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> inputs;
  std::size_t realisations = 150;
  std::int64_t resamples = 200;
  std::vector<double> sample_counts{8, 24};
  std::vector<std::vector<double>> direction_sets;
  std::string models = "both";
  std::uint64_t seed = 1;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    const auto next = [&]() -> std::string {
      if (k + 1 >= argc) {
        std::fprintf(stderr, "error_calibration: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++k];
    };
    if (a == "--in") {
      while (k + 1 < argc && std::string(argv[k + 1]).rfind("--", 0) != 0) inputs.push_back(argv[++k]);
    } else if (a == "--realisations") {
      realisations = std::strtoul(next().c_str(), nullptr, 10);
    } else if (a == "--resamples") {
      resamples = std::strtol(next().c_str(), nullptr, 10);
    } else if (a == "--samples") {
      sample_counts = numbers_of(next());
    } else if (a == "--directions") {
      direction_sets.push_back(numbers_of(next()));
    } else if (a == "--model") {
      models = next();
    } else if (a == "--seed") {
      seed = std::strtoull(next().c_str(), nullptr, 10);
    } else {
      std::fprintf(stderr, "error_calibration: unknown option %s (see the file's header)\n", a.c_str());
      return 2;
    }
  }
  try {
    std::vector<SampledProfile> real;
    for (const auto& path : inputs) real.push_back(read_profile_for_fit(path).sampled);
    if (real.empty()) throw Error::input("no input", {.key = "--in", .expected = "profile-<dir>.h5 files"});
    if (direction_sets.empty()) {
      std::vector<double> all;
      for (const auto& p : real) all.push_back(p.profile.theta_deg);
      direction_sets.push_back(all);
    }
    std::vector<Case> cases;
    for (const std::string model : {"isotropic", "orthotropic"}) {
      if (models != "both" && models != model) continue;
      for (double n : sample_counts)
        for (const auto& dirs : direction_sets) cases.push_back({model, static_cast<std::size_t>(n), dirs});
    }
    std::printf("| model | samples | directions | number | recipe | realisations | bias / error | pull sd | "
                "robust pull | spread | median error |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Case& c : cases) {
      std::vector<SampledProfile> chosen;
      for (double d : c.directions)
        for (const auto& p : real)
          if (p.profile.theta_deg == d) chosen.push_back(p);
      if (chosen.size() != c.directions.size())
        throw Error::input("a direction without its profile", {.key = "--directions", .expected = "directions of --in"});
      const NoiseModel noise = noise_model(chosen);
      Numbers numbers;
      TheoryProfiles truth;
      if (c.model == "isotropic") {
        truth = isotropic_theory(noise, kTrueNu);
        numbers.names = {"nu"};
        numbers.truth = {kTrueNu};
        numbers.fit = [](const std::vector<MeasuredProfile>& d) {
          const NuFit f = fit_nu(d, 0.0, 0.49);
          return std::vector<double>{f.nu, f.chi2_per_dof};
        };
      } else {
        truth = orthotropic_theory(noise, kTrueC);
        numbers.names = {"C11/C33", "C13/C33", "C55/C33"};
        numbers.truth = {kTrueC.c11, kTrueC.c13, kTrueC.c55};
        // The peaks of each direction by both estimators (profile_peaks.hpp): height and
        // position of the shear maximum and of the sigma_zz maximum; the raw estimator's
        // truth is its value on the noiseless theory.
        const char* peak_names[] = {"shear max", "shear max x/h", "zz max", "zz max x/h"};
        for (std::size_t d = 0; d < noise.geometry.size(); ++d) {
          MeasuredProfile exact = noise.geometry[d];
          exact.zz = truth.zz[d];
          exact.xz = truth.xz[d];
          const std::string tag = " " + params::format_number(noise.geometry[d].theta_deg) + " deg";
          const auto raw = raw_peaks(exact).values(), fitted = orthotropic_curve_peaks(exact, kTrueC).values();
          for (std::size_t q = 0; q < raw.size(); ++q) {
            numbers.names.push_back(std::string("raw ") + peak_names[q] + tag);
            numbers.truth.push_back(raw[q]);
            numbers.names.push_back(std::string("fitted ") + peak_names[q] + tag);
            numbers.truth.push_back(fitted[q]);
          }
        }
        numbers.fit = [](const std::vector<MeasuredProfile>& d) {
          const auto f = fit_orthotropic(d, isotropic_constants(fit_nu(d, 0.0, 0.49).nu));
          std::vector<double> v{f.c.c11, f.c.c13, f.c.c55};
          for (const MeasuredProfile& p : d) {
            const auto raw = raw_peaks(p).values(), fitted = orthotropic_curve_peaks(p, f.c).values();
            for (std::size_t q = 0; q < raw.size(); ++q) {
              v.push_back(raw[q]);
              v.push_back(fitted[q]);
            }
          }
          v.push_back(f.chi2_per_dof);
          return v;
        };
      }
      const std::size_t count = numbers.names.size();
      const char* recipes[] = {"bootstrap", "jackknife", "bootstrap x t", "redrawn", "redrawn x t"};
      constexpr int kRecipes = 5;
      std::vector<std::vector<std::vector<double>>> errors(kRecipes, std::vector<std::vector<double>>(count));
      std::vector<std::vector<double>> fitted(count);
      std::vector<double> chi2_per_dof;
      const auto start = std::chrono::steady_clock::now();
      for (std::size_t r = 0; r < realisations; ++r) {
        RandomStream noise_rng(derive_seed(seed, {c.model, std::to_string(c.samples), std::to_string(r), "noise"}));
        RandomStream boot_rng(derive_seed(seed, {c.model, std::to_string(c.samples), std::to_string(r), "bootstrap"}));
        const std::vector<SampledProfile> synthetic = synthetic_profiles(noise, truth, c.samples, noise_rng);
        std::vector<MeasuredProfile> data;
        for (const auto& s : synthetic) data.push_back(s.profile);
        const std::vector<double> value = numbers.fit(data);
        chi2_per_dof.push_back(value[count]);
        const Replicates boot = bootstrap_replicates(synthetic, resamples, boot_rng, count + 1, numbers.fit);
        const Replicates jack = jackknife_replicates(synthetic, count + 1, numbers.fit);
        RandomStream redraw_rng(derive_seed(seed, {c.model, std::to_string(c.samples), std::to_string(r), "bootstrap"}));
        const Replicates redrawn = bootstrap_replicates(synthetic, resamples, redraw_rng, count + 1, numbers.fit, true);
        for (std::size_t k = 0; k < count; ++k) {
          fitted[k].push_back(value[k]);
          errors[0][k].push_back(replicate_sd(boot[k]));
          errors[1][k].push_back(jackknife_se(jack[k]));
          errors[2][k].push_back(std::sqrt(double(c.samples) / double(c.samples - 3)) * replicate_sd(boot[k]));
          errors[3][k].push_back(replicate_sd(redrawn[k]));
          errors[4][k].push_back(std::sqrt(double(c.samples) / double(c.samples - 3)) * replicate_sd(redrawn[k]));
        }
      }
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::string dirs;
      for (double d : c.directions) dirs += (dirs.empty() ? "" : " ") + params::format_number(d);
      for (std::size_t k = 0; k < count; ++k)
        for (int m = 0; m < kRecipes; ++m) {
          const PullSummary s = summarize_pulls(fitted[k], errors[m][k], numbers.truth[k]);
          std::printf("| %s | %zu | %s | %s | %s | %zu | %+.2f | %.2f +- %.2f | %.2f | %.4f | %.4f |\n", c.model.c_str(),
                      c.samples, dirs.c_str(), numbers.names[k].c_str(), recipes[m], s.realisations, s.bias_in_errors,
                      s.pull_sd, s.pull_sd_se, s.robust_pull, s.spread, s.median_error);
        }
      std::sort(chi2_per_dof.begin(), chi2_per_dof.end());
      const auto at = [&](double q) { return chi2_per_dof[static_cast<std::size_t>(q * double(chi2_per_dof.size() - 1))]; };
      std::printf("| %s | %zu | %s | chi2/dof of the right model | median %.2f, 90 %% %.2f, 99 %% %.2f, largest %.2f |\n",
                  c.model.c_str(), c.samples, dirs.c_str(), at(0.5), at(0.9), at(0.99), chi2_per_dof.back());
      std::fprintf(stderr, "error_calibration: %s, %zu samples, %zu directions: %zu realisations in %.0f s\n",
                   c.model.c_str(), c.samples, c.directions.size(), realisations, seconds);
      std::fflush(stdout);
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "error_calibration: %s\n", e.what());
    return 2;
  }
  return 0;
}
