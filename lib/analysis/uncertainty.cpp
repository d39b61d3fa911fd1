#include "analysis/uncertainty.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/bootstrap.hpp"

namespace gsr::analysis {

double small_sample_factor(std::size_t samples, Statistic kind) {
  const double n = static_cast<double>(samples);
  if (samples < 4) return std::nan("");
  return kind == Statistic::weighted_fit ? 1.0 : std::sqrt(n / (n - 3.0));
}

Estimate estimate_from_replicates(double value, const std::vector<double>& replicates, std::size_t samples,
                                  Statistic kind) {
  Estimate e;
  e.value = value;
  e.samples = samples;
  if (replicates.empty()) return e;
  double mean = 0.0;
  for (double v : replicates) mean += v;
  mean /= static_cast<double>(replicates.size());
  e.bias = mean - value;
  e.error = small_sample_factor(samples, kind) * replicate_sd(replicates);
  return e;
}

Estimate ratio_estimate(double a, const std::vector<double>& a_replicates, std::size_t a_samples, double b,
                        const std::vector<double>& b_replicates, std::size_t b_samples, Statistic kind) {
  std::vector<double> ratio;
  const std::size_t n = std::min(a_replicates.size(), b_replicates.size());
  for (std::size_t k = 0; k < n; ++k) ratio.push_back(a_replicates[k] / b_replicates[k]);
  return estimate_from_replicates(a / b, ratio, std::min(a_samples, b_samples), kind);
}

}  // namespace gsr::analysis
