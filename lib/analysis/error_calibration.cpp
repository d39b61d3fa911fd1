#include "analysis/error_calibration.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/elastic_fit.hpp"
#include "analysis/orthotropic_fit.hpp"
#include "core/error.hpp"

namespace gsr::analysis {

NoiseModel noise_model(const std::vector<SampledProfile>& real) {
  NoiseModel m;
  for (const SampledProfile& p : real) {
    if (p.sample_number != real.front().sample_number)
      throw Error::input("noise model: the directions' profiles rest on different samples",
                         {.expected = "the same samples in every direction"});
    if (p.sample_zz.size() < 3)
      throw Error::input("noise model: too few samples", {.value = std::to_string(p.sample_zz.size()),
                                                          .expected = "at least 3 per direction"});
    m.geometry.push_back(p.profile);
    const auto residuals = [](const std::vector<std::vector<double>>& rows) {
      std::vector<double> mean(rows[0].size(), 0.0);
      for (const auto& r : rows)
        for (std::size_t i = 0; i < r.size(); ++i) mean[i] += r[i] / static_cast<double>(rows.size());
      std::vector<std::vector<double>> out = rows;
      for (auto& r : out)
        for (std::size_t i = 0; i < r.size(); ++i) r[i] -= mean[i];
      return out;
    };
    m.residual_zz.push_back(residuals(p.sample_zz));
    m.residual_xz.push_back(residuals(p.sample_xz));
  }
  return m;
}

TheoryProfiles isotropic_theory(const NoiseModel& noise, double nu) {
  TheoryProfiles t;
  for (const MeasuredProfile& p : noise.geometry) {
    std::vector<double> zz, xz;
    theory_profile(p, nu, zz, xz);
    t.zz.push_back(std::move(zz));
    t.xz.push_back(std::move(xz));
  }
  return t;
}

TheoryProfiles orthotropic_theory(const NoiseModel& noise, const OrthotropicConstants& c) {
  TheoryProfiles t;
  OrthotropicProfiles theory(noise.geometry);
  for (std::size_t k = 0; k < noise.geometry.size(); ++k) {
    std::vector<double> zz, xz;
    theory.evaluate(k, c, zz, xz);
    t.zz.push_back(std::move(zz));
    t.xz.push_back(std::move(xz));
  }
  return t;
}

std::vector<SampledProfile> synthetic_profiles(const NoiseModel& noise, const TheoryProfiles& truth,
                                               std::size_t samples, RandomStream& rng) {
  const std::size_t m = noise.samples(), dirs = noise.geometry.size();
  const double scale = 1.0 / std::sqrt(static_cast<double>(m - 1));
  std::vector<SampledProfile> out(dirs);
  for (std::size_t d = 0; d < dirs; ++d) out[d].profile = noise.geometry[d];
  for (std::size_t j = 0; j < samples; ++j) {
    std::vector<double> z(m);
    for (double& v : z) v = rng.normal() * scale;
    for (std::size_t d = 0; d < dirs; ++d) {
      std::vector<double> zz = truth.zz[d], xz = truth.xz[d];
      for (std::size_t s = 0; s < m; ++s)
        for (std::size_t i = 0; i < zz.size(); ++i) {
          zz[i] += z[s] * noise.residual_zz[d][s][i];
          xz[i] += z[s] * noise.residual_xz[d][s][i];
        }
      out[d].sample_zz.push_back(std::move(zz));
      out[d].sample_xz.push_back(std::move(xz));
      out[d].sample_weight.push_back(1.0);
      out[d].sample_number.push_back(static_cast<std::int64_t>(j + 1));
    }
  }
  // The mean profile and its standard error over samples, as coarse-grain writes them.
  for (SampledProfile& sp : out) {
    MeasuredProfile& p = sp.profile;
    const std::size_t g = p.x.size();
    const double n = static_cast<double>(samples);
    p.zz.assign(g, 0.0);
    p.xz.assign(g, 0.0);
    p.se_zz.assign(g, 0.0);
    p.se_xz.assign(g, 0.0);
    for (std::size_t j = 0; j < samples; ++j)
      for (std::size_t i = 0; i < g; ++i) {
        p.zz[i] += sp.sample_zz[j][i] / n;
        p.xz[i] += sp.sample_xz[j][i] / n;
      }
    for (std::size_t j = 0; j < samples; ++j)
      for (std::size_t i = 0; i < g; ++i) {
        p.se_zz[i] += (sp.sample_zz[j][i] - p.zz[i]) * (sp.sample_zz[j][i] - p.zz[i]);
        p.se_xz[i] += (sp.sample_xz[j][i] - p.xz[i]) * (sp.sample_xz[j][i] - p.xz[i]);
      }
    for (std::size_t i = 0; i < g; ++i) {
      p.se_zz[i] = std::sqrt(p.se_zz[i] / (n - 1.0) / n);
      p.se_xz[i] = std::sqrt(p.se_xz[i] / (n - 1.0) / n);
    }
  }
  return out;
}

PullSummary summarize_pulls(const std::vector<double>& fitted, const std::vector<double>& errors, double truth) {
  PullSummary s;
  std::vector<double> pulls, values;
  std::vector<double> stated;
  for (std::size_t k = 0; k < fitted.size(); ++k) {
    if (!(errors[k] > 0.0) || !std::isfinite(errors[k]) || !std::isfinite(fitted[k])) continue;
    pulls.push_back((fitted[k] - truth) / errors[k]);
    values.push_back(fitted[k]);
    stated.push_back(errors[k]);
  }
  const std::size_t n = pulls.size();
  s.realisations = n;
  if (n < 3) return s;
  const auto mean_of = [](const std::vector<double>& v) {
    double m = 0.0;
    for (double x : v) m += x;
    return m / static_cast<double>(v.size());
  };
  const double mean = mean_of(pulls);
  double m2 = 0.0, m4 = 0.0;
  for (double p : pulls) {
    const double d = (p - mean) * (p - mean);
    m2 += d;
    m4 += d * d;
  }
  m2 /= static_cast<double>(n);
  m4 /= static_cast<double>(n);
  s.bias_in_errors = mean;
  s.pull_sd = std::sqrt(m2 * static_cast<double>(n) / static_cast<double>(n - 1));
  // var(s^2) ~ (m4 - m2^2) / n, and d s = d s^2 / (2 s).
  s.pull_sd_se = std::sqrt(std::max(0.0, (m4 - m2 * m2) / static_cast<double>(n))) / (2.0 * s.pull_sd);
  std::sort(pulls.begin(), pulls.end());
  const auto quantile = [&](double q) {
    const double at = q * static_cast<double>(n - 1);
    const auto lo = static_cast<std::size_t>(at);
    const std::size_t hi = std::min(lo + 1, n - 1);
    return pulls[lo] + (at - static_cast<double>(lo)) * (pulls[hi] - pulls[lo]);
  };
  s.robust_pull = 0.5 * (quantile(0.8413447460685429) - quantile(0.15865525393145707));
  const double vm = mean_of(values);
  double vs = 0.0;
  for (double v : values) vs += (v - vm) * (v - vm);
  s.spread = std::sqrt(vs / static_cast<double>(n - 1));
  std::sort(stated.begin(), stated.end());
  s.median_error = stated[n / 2];
  return s;
}

}  // namespace gsr::analysis
