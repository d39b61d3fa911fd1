// The peak quantities of a bottom stress profile (docs/error-calibration.md), by two
// estimators: "raw", the maximum of the measured mean profile (at 0 degrees first
// symmetrised, sigma_zz(x) and -sigma_xz(-x) averaged with sigma_zz(-x) and sigma_xz(x),
// as the vertical load's response is), and "fitted", the maximum of the fitted theory's
// curve. Heights are h sigma / F0 (the largest |sigma_xz|, the largest sigma_zz),
// positions x / h. The raw ones are the vertex of the least-squares parabola over the
// points within kRawPeakReach h of the profile's highest point (the highest point alone,
// or the parabola through it and its two neighbours, jumps with the noise of a broad top,
// and their bootstrap errors are then not calibrated); the fitted curve's are its highest
// point on a fine grid refined by the parabola through its neighbours. At 0 degrees the
// sigma_zz maximum lies on the axis by symmetry (position 0, by both estimators).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "analysis/elastic_fit.hpp"
#include "analysis/orthotropic_layer.hpp"

namespace gsr::analysis {

struct Peaks {
  double xz_height = 0.0, xz_x = 0.0;  // max |h sigma_xz / F0| and its x / h (signed)
  double zz_height = 0.0, zz_x = 0.0;  // max h sigma_zz / F0 and its x / h
  std::array<double, 4> values() const { return {xz_height, xz_x, zz_height, zz_x}; }
};

// The half-width of the raw peaks' parabola, in units of h: 9 points of the usual h / 20
// grid (0.21, not 0.2, so that rounding never decides the outer points). On the noiseless
// theory it moves a position by about 0.01 h and a height by less than 0.1 %. The raw
// peaks' bootstrap errors are widened by bootstrap_student_factor (uncertainty.hpp), as
// the injection experiment requires.
constexpr double kRawPeakReach = 0.21;

// The raw estimator on a profile's own grid (x and sigma / F0 as MeasuredProfile holds them).
Peaks raw_peaks(const MeasuredProfile& p);

// The fitted estimator: orthotropic theory at `c` on a fine grid (step h / 200, symmetric
// about 0) within the profile's x range, its peaks taken as raw_peaks takes them.
Peaks orthotropic_curve_peaks(const MeasuredProfile& p, const OrthotropicConstants& c);

// The peaks of a curve (zz, xz) on grid x, for a layer of thickness h; no symmetrising;
// by the least-squares parabola within reach (in units of x; 0: the three-point parabola).
Peaks curve_peaks(const std::vector<double>& x, const std::vector<double>& zz, const std::vector<double>& xz,
                  double h, double reach = 0.0);

}  // namespace gsr::analysis
