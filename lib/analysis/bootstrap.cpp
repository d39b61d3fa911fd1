#include "analysis/bootstrap.hpp"

#include <algorithm>
#include <cmath>

namespace gsr::analysis {

std::vector<std::int64_t> sample_numbers(const std::vector<SampledProfile>& profiles) {
  std::vector<std::int64_t> samples;
  for (const SampledProfile& in : profiles) samples.insert(samples.end(), in.sample_number.begin(), in.sample_number.end());
  std::sort(samples.begin(), samples.end());
  samples.erase(std::unique(samples.begin(), samples.end()), samples.end());
  return samples;
}

std::vector<MeasuredProfile> resampled(const std::vector<SampledProfile>& profiles,
                                       const std::vector<std::int64_t>& pick) {
  std::vector<MeasuredProfile> data;
  for (const SampledProfile& in : profiles) {
    MeasuredProfile p = in.profile;
    const std::size_t g = p.x.size();
    std::fill(p.zz.begin(), p.zz.end(), 0.0);
    std::fill(p.xz.begin(), p.xz.end(), 0.0);
    double w = 0.0;
    for (std::int64_t number : pick) {
      const auto row = std::find(in.sample_number.begin(), in.sample_number.end(), number);
      if (row == in.sample_number.end()) continue;
      const auto k = static_cast<std::size_t>(row - in.sample_number.begin());
      w += in.sample_weight[k];
      for (std::size_t i = 0; i < g; ++i) {
        p.zz[i] += in.sample_weight[k] * in.sample_zz[k][i];
        p.xz[i] += in.sample_weight[k] * in.sample_xz[k][i];
      }
    }
    if (w == 0.0) return {};
    for (std::size_t i = 0; i < g; ++i) {
      p.zz[i] /= w;
      p.xz[i] /= w;
    }
    data.push_back(std::move(p));
  }
  return data;
}

std::vector<double> bootstrap_se(const std::vector<SampledProfile>& profiles, std::int64_t resamples,
                                 RandomStream& rng, std::size_t numbers, const ProfileFit& fit) {
  if (resamples < 2) return std::vector<double>(numbers, 0.0);
  const std::vector<std::int64_t> samples = sample_numbers(profiles);
  std::vector<double> sum(numbers, 0.0), sum2(numbers, 0.0);
  std::vector<std::int64_t> pick(samples.size());
  for (std::int64_t b = 0; b < resamples; ++b) {
    std::vector<MeasuredProfile> data;
    for (int attempt = 0; data.empty(); ++attempt) {
      if (attempt == 1000) return std::vector<double>(numbers, std::nan(""));
      for (auto& k : pick) k = samples[rng.uniform_index(samples.size())];
      data = resampled(profiles, pick);
    }
    const std::vector<double> v = fit(data);
    for (std::size_t k = 0; k < numbers; ++k) {
      sum[k] += v[k];
      sum2[k] += v[k] * v[k];
    }
  }
  const double n = static_cast<double>(resamples);
  std::vector<double> se(numbers);
  for (std::size_t k = 0; k < numbers; ++k) {
    const double mean = sum[k] / n;
    se[k] = std::sqrt(std::max(0.0, (sum2[k] / n - mean * mean) * n / (n - 1.0)));
  }
  return se;
}

}  // namespace gsr::analysis
