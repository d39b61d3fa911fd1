// Weighted least-squares fit of the plane-strain Poisson ratio nu of isotropic elasticity
// (elastic_layer.hpp: layer of thickness h, free top loaded by a point force, clamped
// bottom, periodic with the DEM's width, windowed like the data) to measured bottom
// stress profiles. chi^2 sums both components (sigma_zz and sigma_xz) of every profile
// given, each point weighted by its standard error; points with a zero error are left out.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gsr::analysis {

// One load direction's measured profile, normalised by F0 (units 1/length).
struct MeasuredProfile {
  double theta_deg = 0.0;
  double h = 0.0, window = 0.0, period = 0.0;
  std::vector<double> x, zz, xz, se_zz, se_xz;
};

struct ChiSquare {
  double value = 0.0;
  std::size_t points = 0;
};
ChiSquare chi_square(const std::vector<MeasuredProfile>& data, double nu);
// Adds profile p's squared residuals against a theory (zz, xz) on its grid, each divided
// by its standard error; points with a zero error are left out. Every fit's chi^2.
void add_residuals(const MeasuredProfile& p, const std::vector<double>& zz, const std::vector<double>& xz,
                   ChiSquare& chi);

// Theory at nu on a profile's own grid: (zz, xz) normalised by F0.
void theory_profile(const MeasuredProfile& p, double nu, std::vector<double>& zz, std::vector<double>& xz);

struct NuFit {
  double nu = 0.0;
  double se_curvature = 0.0;  // from d2 chi^2 / d nu^2: sqrt(2 / chi'')
  double chi2 = 0.0;
  std::size_t points = 0;
  double chi2_per_dof = 0.0;  // chi2 / (points - 1)
  bool at_bound = false;      // the minimum is at nu_min or nu_max
  std::vector<double> scan_nu, scan_chi2;  // the coarse scan (step 0.01)
};

// Coarse scan of [nu_min, nu_max] in steps of 0.01, then golden-section refinement.
NuFit fit_nu(const std::vector<MeasuredProfile>& data, double nu_min, double nu_max);

}  // namespace gsr::analysis
