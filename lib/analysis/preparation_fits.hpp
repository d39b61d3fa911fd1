// The elasticity fits of one preparation's response profiles (what elastic-fit computes):
// the plane-strain nu of isotropic elasticity from the vertical load alone ("vertical",
// when there is one) and from every direction jointly ("joint"), each with its chi^2
// curvature and bootstrap errors; the three stiffness ratios of orthotropic elasticity
// (vertical axis) from every direction jointly, started from the joint isotropic optimum,
// with bootstrap errors; the peaks of every direction's profile by both estimators of
// profile_peaks.hpp with their bootstrap replicates (the same draws as the orthotropic
// fit's); and the theory curves of each fit on every profile's grid. Every bootstrap
// error is uncertainty.hpp's calibrated one, with its bias.
// formats/fit_artifact.hpp writes and reads it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analysis/bootstrap.hpp"
#include "analysis/profile_peaks.hpp"
#include "analysis/uncertainty.hpp"
#include "core/workflow.hpp"

namespace gsr::analysis {

struct IsotropicFitRecord {
  double nu = 0.0, nu_2d = 0.0;                 // plane-strain nu, and nu / (1 - nu)
  double se_curvature = 0.0, se_bootstrap = 0.0;  // se_bootstrap: calibrated (uncertainty.hpp)
  double bias_bootstrap = 0.0;
  double chi2 = 0.0, chi2_per_dof = 0.0;
  std::uint64_t points = 0;
  bool at_bound = false;                        // the optimum sits on a bound of nu_min .. nu_max
};

struct OrthotropicFitRecord {
  double c11 = 0.0, c13 = 0.0, c55 = 0.0;        // over C33
  double c11_se = 0.0, c13_se = 0.0, c55_se = 0.0;  // bootstrap, calibrated (uncertainty.hpp)
  double c11_bias = 0.0, c13_bias = 0.0, c55_bias = 0.0;
  double chi2 = 0.0, chi2_per_dof = 0.0;
  std::uint64_t points = 0;
  bool converged = true;
};

// The theory of one fit for one direction tag ("45deg"): x / h and h sigma / F0 of both
// components on the profile's grid.
struct FitCurve {
  std::string direction;
  std::vector<double> x_over_h, h_sigma_zz, h_sigma_xz;
};

struct IsotropicFitResult {
  std::string name;  // "vertical" or "joint"
  IsotropicFitRecord record;
  std::vector<double> scan_nu, scan_chi2;  // the coarse chi^2 scan
  std::vector<FitCurve> curves;            // at this nu, for every input direction
};

// One direction's peaks by one estimator ("raw" or "orthotropic"): the four numbers of
// Peaks, each with its calibrated error and bias, and their bootstrap replicates.
struct PeakEstimates {
  std::string estimator, direction;
  std::array<Estimate, 4> numbers;                // in Peaks::values() order
  std::array<std::vector<double>, 4> replicates;  // per number, one value per draw
  double model_chi2_per_dof = 0.0;                // "orthotropic": the fit's chi2/dof; "raw": 0
};

struct PreparationFits {
  std::vector<IsotropicFitResult> isotropic;  // "vertical" (if a 0-degree profile is given), "joint"
  OrthotropicFitRecord orthotropic;
  std::vector<FitCurve> orthotropic_curves;
  std::vector<PeakEstimates> peaks;  // per direction: "raw", then "orthotropic"
  std::size_t samples = 0;           // the independent samples behind every error
  std::string summary;  // one log line
};

// `inputs`: the profiles of one preparation, one per direction. `seed` drives the
// bootstraps (one stream per fit, derived from seed, preparation and fit name). Throws a
// bad-input error naming `first_input` when no profile point has an error bar.
PreparationFits fit_preparation(const std::vector<SampledProfile>& inputs, const ElasticFitParams& params,
                                std::uint64_t seed, const std::string& preparation,
                                const std::string& first_input);

}  // namespace gsr::analysis
