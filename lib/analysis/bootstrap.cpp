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
                                       const std::vector<std::int64_t>& pick, bool redraw_errors) {
  std::vector<MeasuredProfile> data;
  for (const SampledProfile& in : profiles) {
    MeasuredProfile p = in.profile;
    const std::size_t g = p.x.size();
    std::fill(p.zz.begin(), p.zz.end(), 0.0);
    std::fill(p.xz.begin(), p.xz.end(), 0.0);
    double w = 0.0;
    std::vector<std::size_t> rows;  // the drawn rows of this direction, repeats included
    for (std::int64_t number : pick) {
      const auto row = std::find(in.sample_number.begin(), in.sample_number.end(), number);
      if (row == in.sample_number.end()) continue;
      const auto k = static_cast<std::size_t>(row - in.sample_number.begin());
      rows.push_back(k);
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
    if (redraw_errors) {
      const double n = static_cast<double>(rows.size());
      for (std::size_t i = 0; i < g; ++i) {
        double mz = 0.0, mx = 0.0, sz = 0.0, sx = 0.0;
        for (std::size_t k : rows) {
          mz += in.sample_zz[k][i] / n;
          mx += in.sample_xz[k][i] / n;
        }
        for (std::size_t k : rows) {
          sz += (in.sample_zz[k][i] - mz) * (in.sample_zz[k][i] - mz);
          sx += (in.sample_xz[k][i] - mx) * (in.sample_xz[k][i] - mx);
        }
        // A point the original profile leaves out (error 0) stays out.
        p.se_zz[i] = in.profile.se_zz[i] > 0.0 && n > 1.0 ? std::sqrt(sz / (n - 1.0) / n) : 0.0;
        p.se_xz[i] = in.profile.se_xz[i] > 0.0 && n > 1.0 ? std::sqrt(sx / (n - 1.0) / n) : 0.0;
      }
    }
    data.push_back(std::move(p));
  }
  return data;
}

Replicates bootstrap_replicates(const std::vector<SampledProfile>& profiles, std::int64_t resamples,
                                RandomStream& rng, std::size_t numbers, const ProfileFit& fit, bool redraw_errors) {
  Replicates out(numbers);
  if (resamples < 2) return out;
  const std::vector<std::int64_t> samples = sample_numbers(profiles);
  std::vector<std::int64_t> pick(samples.size());
  for (std::int64_t b = 0; b < resamples; ++b) {
    std::vector<MeasuredProfile> data;
    for (int attempt = 0; data.empty(); ++attempt) {
      if (attempt == 1000) return Replicates(numbers);
      for (auto& k : pick) k = samples[rng.uniform_index(samples.size())];
      data = resampled(profiles, pick, redraw_errors);
    }
    const std::vector<double> v = fit(data);
    for (std::size_t k = 0; k < numbers; ++k) out[k].push_back(v[k]);
  }
  return out;
}

Replicates jackknife_replicates(const std::vector<SampledProfile>& profiles, std::size_t numbers,
                                const ProfileFit& fit) {
  const std::vector<std::int64_t> samples = sample_numbers(profiles);
  Replicates out(numbers);
  if (samples.size() < 2) return out;
  for (std::size_t left_out = 0; left_out < samples.size(); ++left_out) {
    std::vector<std::int64_t> pick;
    for (std::size_t k = 0; k < samples.size(); ++k)
      if (k != left_out) pick.push_back(samples[k]);
    const std::vector<MeasuredProfile> data = resampled(profiles, pick);
    if (data.empty()) return Replicates(numbers);
    const std::vector<double> v = fit(data);
    for (std::size_t k = 0; k < numbers; ++k) out[k].push_back(v[k]);
  }
  return out;
}

double replicate_sd(const std::vector<double>& replicates) {
  const std::size_t n = replicates.size();
  if (n < 2) return 0.0;
  double mean = 0.0;
  for (double v : replicates) mean += v;
  mean /= static_cast<double>(n);
  double ss = 0.0;
  for (double v : replicates) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(n - 1));
}

double jackknife_se(const std::vector<double>& leave_one_out) {
  // sqrt((n - 1) / n sum (v_i - mean)^2) = (n - 1) / sqrt(n) times the replicates' sd.
  const double n = static_cast<double>(leave_one_out.size());
  return leave_one_out.size() < 2 ? 0.0 : replicate_sd(leave_one_out) * (n - 1.0) / std::sqrt(n);
}

std::vector<double> bootstrap_se(const std::vector<SampledProfile>& profiles, std::int64_t resamples,
                                 RandomStream& rng, std::size_t numbers, const ProfileFit& fit) {
  if (resamples < 2) return std::vector<double>(numbers, 0.0);
  const Replicates r = bootstrap_replicates(profiles, resamples, rng, numbers, fit);
  std::vector<double> se(numbers);
  for (std::size_t k = 0; k < numbers; ++k) se[k] = r[k].empty() ? std::nan("") : replicate_sd(r[k]);
  return se;
}

}  // namespace gsr::analysis
