// The largest difference between two bottom stress profiles on one grid, over both
// components: how the analysis tests compare a theory with another solution.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "analysis/elastic_layer.hpp"

inline double max_diff(const std::vector<gsr::analysis::BottomStress>& a,
                       const std::vector<gsr::analysis::BottomStress>& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    d = std::max({d, std::fabs(a[k].sigma_zz - b[k].sigma_zz), std::fabs(a[k].sigma_xz - b[k].sigma_xz)});
  return d;
}
