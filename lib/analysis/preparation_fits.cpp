#include "analysis/preparation_fits.hpp"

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
  const double se_boot = bootstrap_se(chosen, fp.bootstrap_resamples, rng, 1, [&](const std::vector<MeasuredProfile>& data) {
    return std::vector<double>{fit_nu(data, fp.nu_min, fp.nu_max).nu};
  })[0];
  IsotropicFitResult r;
  r.name = name;
  r.record = {.nu = fit.nu, .nu_2d = nu_2d_from_nu(fit.nu), .se_curvature = fit.se_curvature,
              .se_bootstrap = se_boot, .chi2 = fit.chi2, .chi2_per_dof = fit.chi2_per_dof,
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
  RandomStream rng(derive_seed(seed, {preparation, "orthotropic", "bootstrap"}));
  const std::vector<double> se = bootstrap_se(inputs, fp.bootstrap_resamples, rng, 3, [&](const std::vector<MeasuredProfile>& resample) {
    const auto f = fit_orthotropic(resample, fit.c);
    return std::vector<double>{f.c.c11, f.c.c13, f.c.c55};
  });
  out.orthotropic = {.c11 = fit.c.c11, .c13 = fit.c.c13, .c55 = fit.c.c55, .c11_se = se[0], .c13_se = se[1],
                     .c55_se = se[2], .chi2 = fit.chi2, .chi2_per_dof = fit.chi2_per_dof,
                     .points = std::uint64_t{fit.points}, .converged = fit.converged};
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
