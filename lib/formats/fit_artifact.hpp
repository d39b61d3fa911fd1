// The fit artifact (elastic-fit's gsr.fit): its attribute and dataset names, written and
// read here only. Per preparation: isotropic fits "vertical" (the vertical load alone,
// when there is one) and "joint" (every direction), the orthotropic fit over every
// direction, and the theory curves of each on the profiles' grids.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "analysis/preparation_fits.hpp"
#include "analysis/profile_peaks.hpp"
#include "artifact/reader.hpp"
#include "artifact/types.hpp"
#include "artifact/writer.hpp"
#include "core/error.hpp"
#include "core/workflow.hpp"

namespace gsr::analysis {

// The theory of one fit ("vertical", "joint", "orthotropic") for one direction tag ("45deg").
inline std::string fit_curve_group(const std::string& fit, const std::string& direction) {
  return "curves/" + fit + "/" + direction + "/";
}

// The direction tags that have a curve of `fit`, in the artifact's order.
inline std::vector<std::string> fit_curve_directions(const artifact::ArtifactReader& in, const std::string& fit) {
  std::vector<std::string> dirs;
  const std::string head = "curves/" + fit + "/", tail = "/x_over_h";
  for (const std::string& name : in.dataset_names())
    if (name.starts_with(head) && name.ends_with(tail) && name.size() > head.size() + tail.size())
      dirs.push_back(name.substr(head.size(), name.size() - head.size() - tail.size()));
  return dirs;
}

inline void write_isotropic_fit(artifact::ArtifactWriter& out, const std::string& name, const IsotropicFitRecord& f) {
  out.attribute("nu_" + name, f.nu);
  out.attribute("nu_2d_" + name, f.nu_2d);
  out.attribute("nu_" + name + "_se_curvature", f.se_curvature);
  out.attribute("nu_" + name + "_se_bootstrap", f.se_bootstrap);
  out.attribute("nu_" + name + "_bias_bootstrap", f.bias_bootstrap);
  out.attribute("chi2_" + name, f.chi2);
  out.attribute("chi2_per_dof_" + name, f.chi2_per_dof);
  out.attribute("points_" + name, f.points);
  out.attribute("nu_" + name + "_at_bound", std::int64_t{f.at_bound ? 1 : 0});
}

inline void write_orthotropic_fit(artifact::ArtifactWriter& out, const OrthotropicFitRecord& f) {
  const std::tuple<const char*, double, double, double> ratios[] = {
      {"c11", f.c11, f.c11_se, f.c11_bias}, {"c13", f.c13, f.c13_se, f.c13_bias}, {"c55", f.c55, f.c55_se, f.c55_bias}};
  for (const auto& [name, value, se, bias] : ratios) {
    const std::string key = std::string("orthotropic_") + name + "_over_c33";
    out.attribute(key, value);
    out.attribute(key + "_se_bootstrap", se);
    out.attribute(key + "_bias_bootstrap", bias);
  }
  out.attribute("chi2_orthotropic", f.chi2);
  out.attribute("chi2_per_dof_orthotropic", f.chi2_per_dof);
  out.attribute("points_orthotropic", f.points);
  out.attribute("orthotropic_converged", std::int64_t{f.converged ? 1 : 0});
}

// One theory curve: x / h and h sigma / F0 of both components on the profile's grid.
inline void write_fit_curve(artifact::ArtifactWriter& out, const std::string& fit, const std::string& direction,
                            const std::vector<double>& x_over_h, const std::vector<double>& h_sigma_zz,
                            const std::vector<double>& h_sigma_xz) {
  const std::string g = fit_curve_group(fit, direction);
  const std::string theory = fit == "orthotropic" ? "orthotropic theory" : "theory";
  out.write(g + "x_over_h", x_over_h, "1", "x / h of the profile's grid");
  out.write(g + "h_sigma_zz", h_sigma_zz, "1", theory + " h sigma_zz / F0 on the profile's x grid");
  out.write(g + "h_sigma_xz", h_sigma_xz, "1", theory + " h sigma_xz / F0 on the profile's x grid");
}

// One theory curve as read back, or nullopt when the artifact has no curve of `fit` for
// `direction` (the schema has checked the three datasets' extents agree).
inline std::optional<FitCurve> read_fit_curve(const artifact::ArtifactReader& in, const std::string& fit,
                                              const std::string& direction) {
  const std::string g = fit_curve_group(fit, direction);
  if (!in.has(g + "x_over_h")) return std::nullopt;
  return FitCurve{direction, in.doubles(g + "x_over_h"), in.doubles(g + "h_sigma_zz"), in.doubles(g + "h_sigma_xz")};
}

// The group of one direction's peaks by one estimator ("raw", "orthotropic").
inline std::string peaks_group(const std::string& estimator, const std::string& direction) {
  return "peaks/" + estimator + "/" + direction + "/";
}

// What every *_se_bootstrap of a fit artifact is (docs/error-calibration.md).
inline const char* const kFitErrorMethod =
    "bootstrap over samples (the same draws for every direction; each draw refitted with its own error bars "
    "as weights): standard deviation of the replicates (NaN below 4 samples; the raw peaks' replicates "
    "widened about their mean by sqrt(n / (n - 3))), calibrated by bench/error_calibration "
    "(docs/error-calibration.md); bias = mean of the replicates - value";

inline void write_peaks(artifact::ArtifactWriter& out, const PeakEstimates& p) {
  const std::string g = peaks_group(p.estimator, p.direction);
  std::vector<double> value, error, bias, replicates;
  for (std::size_t q = 0; q < 4; ++q) {
    value.push_back(p.numbers[q].value);
    error.push_back(p.numbers[q].error);
    bias.push_back(p.numbers[q].bias);
    replicates.insert(replicates.end(), p.replicates[q].begin(), p.replicates[q].end());
  }
  const bool raw = p.estimator == "raw";
  const std::string what = raw ? "of the mean profile (the vertex of the least-squares parabola within " +
                                     params::format_number(analysis::kRawPeakReach) +
                                     " h of the highest point; at 0 deg the sigma_zz maximum on the axis)"
                               : "of the orthotropic fit's curve";
  out.write(g + "value", value, "1", "peaks " + what + ": max |h sigma_xz / F0|, its x / h, max h sigma_zz / F0, its x / h");
  out.write(g + "se", error, "1", "calibrated bootstrap error of each peak number (attribute error_method)");
  out.write(g + "bias", bias, "1", "bootstrap bias of each peak number (mean of the replicates - value)");
  out.write(g + "replicates", replicates, "1",
            std::string("each peak number on every bootstrap draw, number by number (4 x draws)") +
                (raw ? "; widened about their mean by sqrt(n / (n - 3))" : ""));
}

// Every fit of `fits` and its curves, in the artifact's order (the attributes "preparation"
// and "errors_<direction>" are the caller's: they describe the inputs).
inline void write_fits(artifact::ArtifactWriter& out, const PreparationFits& fits) {
  for (const IsotropicFitResult& f : fits.isotropic) {
    write_isotropic_fit(out, f.name, f.record);
    out.write("scan/" + f.name + "/nu", f.scan_nu, "1", "nu of the coarse chi^2 scan");
    out.write("scan/" + f.name + "/chi2", f.scan_chi2, "1", "chi^2 at each nu of the scan");
    for (const FitCurve& c : f.curves) write_fit_curve(out, f.name, c.direction, c.x_over_h, c.h_sigma_zz, c.h_sigma_xz);
  }
  write_orthotropic_fit(out, fits.orthotropic);
  for (const FitCurve& c : fits.orthotropic_curves)
    write_fit_curve(out, "orthotropic", c.direction, c.x_over_h, c.h_sigma_zz, c.h_sigma_xz);
  out.attribute("error_method", std::string(kFitErrorMethod));
  out.attribute("error_samples", std::uint64_t{fits.samples});
  for (const PeakEstimates& p : fits.peaks) write_peaks(out, p);
}

// One direction's peaks by one estimator, read back (direction: a tag of the caller's own
// profiles, never a name taken from the file). Throws a bad-input error naming the file
// and dataset when the group is missing or its extents disagree.
inline PeakEstimates read_peaks(const artifact::ArtifactReader& in, const std::string& estimator,
                                const std::string& direction) {
  const std::string g = peaks_group(estimator, direction);
  PeakEstimates p{.estimator = estimator, .direction = direction,
                  .model_chi2_per_dof = estimator == "raw" ? 0.0 : in.number("chi2_per_dof_orthotropic")};
  const auto value = in.doubles(g + "value"), se = in.doubles(g + "se"), bias = in.doubles(g + "bias"),
             replicates = in.doubles(g + "replicates");
  for (const auto& [name, v] : {std::pair{"value", &value}, {"se", &se}, {"bias", &bias}})
    if (v->size() != 4)
      throw Error::input("a peaks dataset of the wrong length", {.file = in.path().string(), .key = g + name,
                                                                 .value = std::to_string(v->size()), .expected = "4"});
  if (replicates.size() % 4 != 0)
    throw Error::input("peak replicates not 4 x draws", {.file = in.path().string(), .key = g + "replicates",
                                                          .value = std::to_string(replicates.size()),
                                                          .expected = "a multiple of 4"});
  const std::size_t draws = replicates.size() / 4;
  const std::uint64_t samples = in.unsigned_integer("error_samples");
  for (std::size_t q = 0; q < 4; ++q) {
    p.numbers[q] = {.value = value[q], .error = se[q], .bias = bias[q], .samples = samples};
    p.replicates[q].assign(replicates.begin() + q * draws, replicates.begin() + (q + 1) * draws);
  }
  return p;
}

struct FitArtifact {
  std::string preparation;
  std::optional<IsotropicFitRecord> vertical;
  IsotropicFitRecord joint;
  OrthotropicFitRecord orthotropic;
};

inline IsotropicFitRecord read_isotropic_fit(const artifact::ArtifactReader& in, const std::string& name) {
  IsotropicFitRecord f;
  f.nu = in.number("nu_" + name);
  f.nu_2d = in.number("nu_2d_" + name);
  f.se_curvature = in.number("nu_" + name + "_se_curvature");
  f.se_bootstrap = in.number("nu_" + name + "_se_bootstrap");
  f.bias_bootstrap = in.number("nu_" + name + "_bias_bootstrap");
  f.chi2 = in.number("chi2_" + name);
  f.chi2_per_dof = in.number("chi2_per_dof_" + name);
  f.points = in.unsigned_integer("points_" + name);
  f.at_bound = in.integer("nu_" + name + "_at_bound") != 0;
  return f;
}

// The numbers of a fit artifact (not its curves); `in` is open as a gsr.fit.
inline FitArtifact read_fit(const artifact::ArtifactReader& in) {
  FitArtifact f;
  f.preparation = in.choice("preparation", kPreparations);
  if (in.attributes().contains("nu_vertical")) f.vertical = read_isotropic_fit(in, "vertical");
  f.joint = read_isotropic_fit(in, "joint");
  OrthotropicFitRecord& o = f.orthotropic;
  o.c11 = in.number("orthotropic_c11_over_c33");
  o.c13 = in.number("orthotropic_c13_over_c33");
  o.c55 = in.number("orthotropic_c55_over_c33");
  o.c11_se = in.number("orthotropic_c11_over_c33_se_bootstrap");
  o.c13_se = in.number("orthotropic_c13_over_c33_se_bootstrap");
  o.c55_se = in.number("orthotropic_c55_over_c33_se_bootstrap");
  o.c11_bias = in.number("orthotropic_c11_over_c33_bias_bootstrap");
  o.c13_bias = in.number("orthotropic_c13_over_c33_bias_bootstrap");
  o.c55_bias = in.number("orthotropic_c55_over_c33_bias_bootstrap");
  o.chi2 = in.number("chi2_orthotropic");
  o.chi2_per_dof = in.number("chi2_per_dof_orthotropic");
  o.points = in.unsigned_integer("points_orthotropic");
  o.converged = in.integer("orthotropic_converged") != 0;
  return f;
}

}  // namespace gsr::analysis
