// The theory's bottom stress profile for given constants, without a fit: what
// `elastic-fit --predict` prints. The isotropic layer (nu) or the orthotropic one (C11, C13,
// C33, C55; periodic, period W), under a unit force at theta from the vertical, windowed
// like the measured profiles. A request the theory cannot answer is an input error naming
// the option (--nu, --c11, ...).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace gsr::analysis {

struct TheoryRequest {
  std::string model = "isotropic";  // or "orthotropic"
  double nu = 0.25;
  std::optional<double> c11, c13, c33, c55;
  double theta_deg = 0.0, h = 1.0, window = 0.0, period = 0.0;  // period 0: an infinite layer
  std::vector<double> x_over_h;                                   // empty: -3 .. 3 by 0.05
};

struct TheoryProfile {
  std::vector<double> x_over_h, h_sigma_zz, h_sigma_xz;  // h sigma / F0
};

TheoryProfile theory_profile(const TheoryRequest& request);

}  // namespace gsr::analysis
