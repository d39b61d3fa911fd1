#include "analysis/uncertainty.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/bootstrap.hpp"

namespace gsr::analysis {

double mean_error_factor(std::size_t samples) {
  const double n = static_cast<double>(samples);
  return samples < 4 ? std::nan("") : std::sqrt((n - 1.0) / (n - 3.0));
}

double bootstrap_student_factor(std::size_t samples) {
  const double n = static_cast<double>(samples);
  return samples < 4 ? std::nan("") : std::sqrt(n / (n - 3.0));
}

void widen_replicates(std::vector<double>& replicates, double factor) {
  if (replicates.empty()) return;
  double mean = 0.0;
  for (double v : replicates) mean += v;
  mean /= static_cast<double>(replicates.size());
  for (double& v : replicates) v = mean + factor * (v - mean);
}

Estimate estimate_from_replicates(double value, const std::vector<double>& replicates, std::size_t samples) {
  Estimate e;
  e.value = value;
  e.samples = samples;
  if (replicates.empty()) return e;
  if (samples < 4) {
    e.error = e.bias = std::nan("");
    return e;
  }
  double mean = 0.0;
  for (double v : replicates) mean += v;
  mean /= static_cast<double>(replicates.size());
  e.bias = mean - value;
  e.error = replicate_sd(replicates);
  return e;
}

Estimate ratio_estimate(double a, const std::vector<double>& a_replicates, std::size_t a_samples, double b,
                        const std::vector<double>& b_replicates, std::size_t b_samples) {
  std::vector<double> ratio;
  const std::size_t n = std::min(a_replicates.size(), b_replicates.size());
  for (std::size_t k = 0; k < n; ++k) ratio.push_back(a_replicates[k] / b_replicates[k]);
  return estimate_from_replicates(a / b, ratio, std::min(a_samples, b_samples));
}

}  // namespace gsr::analysis
