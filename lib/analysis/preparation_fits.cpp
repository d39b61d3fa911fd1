#include "analysis/preparation_fits.hpp"

#include <cmath>
#include <cstdio>

#include "analysis/elastic_fit.hpp"
#include "analysis/elastic_layer.hpp"
#include "analysis/orthotropic_fit.hpp"
#include "analysis/orthotropic_layer.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"

namespace gsr::analysis {

namespace {

std::vector<MeasuredProfile> profiles_of(const std::vector<SampledProfile>& in) {
  std::vector<MeasuredProfile> data;
  for (const auto& s : in) data.push_back(s.profile);
  return data;
}

// x / h of a profile's grid, and h sigma / F0 from sigma / F0.
FitCurve scaled_curve(const MeasuredProfile& p, std::vector<double> zz, std::vector<double> xz) {
  FitCurve c;
  c.direction = direction_tag(p.theta_deg);
  for (double& v : zz) v *= p.h;
  for (double& v : xz) v *= p.h;
  c.x_over_h = p.x;
  for (double& v : c.x_over_h) v /= p.h;
  c.h_sigma_zz = std::move(zz);
  c.h_sigma_xz = std::move(xz);
  return c;
}

// The calibrated estimate of a bootstrapped number: no error without a bootstrap asked
// for (resamples < 2), NaN when no draw was possible.
Estimate estimate_of(double value, const std::vector<double>& replicates, std::size_t samples, std::int64_t resamples) {
  if (resamples < 2) return {.value = value, .samples = samples};
  if (replicates.empty()) return {.value = value, .error = std::nan(""), .bias = std::nan(""), .samples = samples};
  return estimate_from_replicates(value, replicates, samples);
}

// Every bootstrap of a fit redraws the error bars it is weighted by (bootstrap.hpp).
constexpr bool kRedrawErrors = true;

IsotropicFitResult fit_isotropic(const std::string& name, const std::vector<SampledProfile>& chosen,
                                 const std::vector<SampledProfile>& all, const ElasticFitParams& fp,
                                 std::uint64_t seed, const std::string& preparation,
                                 const std::string& first_input) {
  const auto fit = fit_nu(profiles_of(chosen), fp.nu_min, fp.nu_max);
  if (fit.points < 2)
    throw Error::input("no profile point with an error bar to fit",
                       {.file = first_input, .key = "profile/se_samples_zz",
                        .expected = "at least two overloads in the linear regime"});
  RandomStream rng(derive_seed(seed, {preparation, name, "bootstrap"}));
  const Replicates boot = bootstrap_replicates(
      chosen, fp.bootstrap_resamples, rng, 1,
      [&](const std::vector<MeasuredProfile>& data) { return std::vector<double>{fit_nu(data, fp.nu_min, fp.nu_max).nu}; },
      kRedrawErrors);
  const Estimate nu = estimate_of(fit.nu, boot[0], sample_numbers(chosen).size(), fp.bootstrap_resamples);
  IsotropicFitResult r;
  r.name = name;
  r.record = {.nu = fit.nu, .nu_2d = nu_2d_from_nu(fit.nu), .se_curvature = fit.se_curvature,
              .se_bootstrap = nu.error, .bias_bootstrap = nu.bias, .chi2 = fit.chi2, .chi2_per_dof = fit.chi2_per_dof,
              .points = std::uint64_t{fit.points}, .at_bound = fit.at_bound};
  r.scan_nu = fit.scan_nu;
  r.scan_chi2 = fit.scan_chi2;
  for (const auto& in : all) {  // the theory at this fit's nu, for every direction
    std::vector<double> zz, xz;
    theory_profile(in.profile, fit.nu, zz, xz);
    r.curves.push_back(scaled_curve(in.profile, std::move(zz), std::move(xz)));
  }
  return r;
}

}  // namespace

PreparationFits fit_preparation(const std::vector<SampledProfile>& inputs, const ElasticFitParams& fp,
                                std::uint64_t seed, const std::string& preparation,
                                const std::string& first_input) {
  PreparationFits out;
  out.summary = preparation + ":";
  std::vector<SampledProfile> vertical;
  for (const auto& in : inputs)
    if (in.profile.theta_deg == 0.0) vertical.push_back(in);
  if (!vertical.empty())
    out.isotropic.push_back(fit_isotropic("vertical", vertical, inputs, fp, seed, preparation, first_input));
  out.isotropic.push_back(fit_isotropic("joint", inputs, inputs, fp, seed, preparation, first_input));
  for (const auto& f : out.isotropic) {
    char line[200];
    std::snprintf(line, sizeof line, " %s nu = %.3f +- %.3f (curvature) +- %.3f (bootstrap), chi2/dof %.2f;",
                  f.name.c_str(), f.record.nu, f.record.se_curvature, f.record.se_bootstrap, f.record.chi2_per_dof);
    out.summary += line;
  }

  // Orthotropic elasticity jointly over every direction, from the isotropic joint optimum.
  const std::vector<MeasuredProfile> data = profiles_of(inputs);
  const auto fit = fit_orthotropic(data, isotropic_constants(out.isotropic.back().record.nu));
  // Per draw: the three ratios, then per direction the raw and the fitted curve's peaks.
  const auto numbers = [&](const std::vector<MeasuredProfile>& profiles, const OrthotropicConstants& c) {
    std::vector<double> v{c.c11, c.c13, c.c55};
    for (const MeasuredProfile& p : profiles) {
      for (double x : raw_peaks(p).values()) v.push_back(x);
      for (double x : orthotropic_curve_peaks(p, c).values()) v.push_back(x);
    }
    return v;
  };
  const std::vector<double> value = numbers(data, fit.c);
  RandomStream rng(derive_seed(seed, {preparation, "orthotropic", "bootstrap"}));
  Replicates boot = bootstrap_replicates(inputs, fp.bootstrap_resamples, rng, value.size(),
                                         [&](const std::vector<MeasuredProfile>& resample) {
                                           return numbers(resample, fit_orthotropic(resample, fit.c).c);
                                         },
                                         kRedrawErrors);
  out.samples = sample_numbers(inputs).size();
  const auto estimate = [&](std::size_t k) { return estimate_of(value[k], boot[k], out.samples, fp.bootstrap_resamples); };
  const Estimate c11 = estimate(0), c13 = estimate(1), c55 = estimate(2);
  out.orthotropic = {.c11 = fit.c.c11, .c13 = fit.c.c13, .c55 = fit.c.c55, .c11_se = c11.error, .c13_se = c13.error,
                     .c55_se = c55.error, .c11_bias = c11.bias, .c13_bias = c13.bias, .c55_bias = c55.bias,
                     .chi2 = fit.chi2, .chi2_per_dof = fit.chi2_per_dof,
                     .points = std::uint64_t{fit.points}, .converged = fit.converged};
  for (std::size_t d = 0; d < data.size(); ++d)
    for (std::size_t e = 0; e < 2; ++e) {
      PeakEstimates p{.estimator = e == 0 ? "raw" : "orthotropic", .direction = direction_tag(data[d].theta_deg),
                      .model_chi2_per_dof = e == 0 ? 0.0 : fit.chi2_per_dof};
      for (std::size_t q = 0; q < 4; ++q) {
        const std::size_t k = 3 + 8 * d + 4 * e + q;
        // A raw peak's spread times a mean's factor (uncertainty.hpp); the stored replicates
        // are the widened ones, so a ratio or difference built from them inherits it.
        if (e == 0 && out.samples >= 4) widen_replicates(boot[k], bootstrap_student_factor(out.samples));
        p.numbers[q] = estimate(k);
        p.replicates[q] = boot[k];
      }
      out.peaks.push_back(std::move(p));
    }
  const std::vector<double> se{c11.error, c13.error, c55.error};
  OrthotropicProfiles theory(data);
  for (std::size_t k = 0; k < data.size(); ++k) {
    std::vector<double> zz, xz;
    theory.evaluate(k, fit.c, zz, xz);
    out.orthotropic_curves.push_back(scaled_curve(data[k], std::move(zz), std::move(xz)));
  }
  char line[240];
  std::snprintf(line, sizeof line,
                " orthotropic C11/C33 = %.3f +- %.3f, C13/C33 = %.3f +- %.3f, C55/C33 = %.3f +- %.3f, chi2/dof %.2f;",
                fit.c.c11, se[0], fit.c.c13, se[1], fit.c.c55, se[2], fit.chi2_per_dof);
  out.summary += line;
  return out;
}

}  // namespace gsr::analysis
