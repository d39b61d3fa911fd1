// The load-angle sweep in numbers (make angles): the peaks of each direction's response
// profile, measured and as the elasticity fits draw them, and the superposition test of
// the responses to +theta and -theta.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace gsr::report {

// One extremum of a profile: its height and where it lies (x / h); NaN where unknown.
struct Peak {
  double value, value_se, x, x_se;
};
// Mean and standard error over samples of the x at each sample's largest (sign +1) or
// smallest (sign -1) value; per_sample holds samples x grid values row by row. Both NaN
// without a sample, the error NaN for one. A length that is not a multiple of the grid is
// a bad-input error naming file and key.
struct PeakPosition {
  double x, x_se;
};
PeakPosition peak_position_over_samples(const std::vector<double>& x, const std::vector<double>& per_sample,
                                        double sign, const std::string& file = "",
                                        const std::string& key = "samples/...");

struct ProfilePeaks {
  Peak zz_max, xz_max, xz_min;  // the sigma_zz maximum, the sigma_xz maximum and minimum
};

// Measured: the heights from the mean profile (with its error bar there), the positions
// from each sample's own profile (mean and standard error over samples). per_sample_* hold
// samples x grid values (any positive scale), row by row.
ProfilePeaks measured_peaks(const std::vector<double>& x, const std::vector<double>& zz, const std::vector<double>& zz_se,
                            const std::vector<double>& xz, const std::vector<double>& xz_se,
                            const std::vector<double>& per_sample_zz, const std::vector<double>& per_sample_xz);

// A theory curve on a grid: its extrema, without errors.
ProfilePeaks curve_peaks(const std::vector<double>& x, const std::vector<double>& zz, const std::vector<double>& xz);

// In the linear regime the response to a load at +theta plus that at -theta is 2 cos(theta)
// times the response to the vertical load (same load point, same magnitude). The residual
//   max |R(+theta) + R(-theta) - 2 cos(theta) R(0)| / max |R(0)|
// over every bottom grain and both force components; the arrays are one load point's
// force changes (fx then fy may be passed as separate arrays of equal length).
double superposition_residual(const std::vector<double>& plus_fx, const std::vector<double>& plus_fy,
                              const std::vector<double>& minus_fx, const std::vector<double>& minus_fy,
                              const std::vector<double>& vertical_fx, const std::vector<double>& vertical_fy,
                              double cos_theta);

}  // namespace gsr::report
