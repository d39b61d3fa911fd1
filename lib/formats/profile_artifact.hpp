// A profile artifact (coarse-grain's gsr.profile) as the elastic fits read it: the mean
// bottom stresses and their errors between samples, and the per-sample rows of the
// bootstrap.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "formats/schemas.hpp"
#include "analysis/bootstrap.hpp"
#include "analysis/coarse_grain.hpp"
#include "analysis/elastic_fit.hpp"
#include "artifact/reader.hpp"
#include "artifact/types.hpp"
#include "core/error.hpp"
#include "core/workflow.hpp"

namespace gsr::analysis {

// What a profile artifact says about the profile besides its numbers.
struct ProfileHeader {
  std::string preparation;
  double direction_deg = 0.0;
  double layer_thickness = 0.0;  // h, the mean over the samples
  double mean_diameter = 0.0;
  double window = 0.0;           // l of the window sum
  double width = 0.0;            // the period W
  std::uint64_t overloads_excluded = 0, overloads_total = 0;
  bool nonlinear_included = false;  // the diagnostic --all-overloads
  std::vector<std::int64_t> sample_numbers;  // of the samples given, in their order
};

// Writes coarse-grain's profile `p` on `grid` (x, not divided by h) with its header: the
// mean profile and both error bars, the same scaled by h, and the per-sample rows.
void write_profile(artifact::ArtifactWriter& out, const ProfileHeader& header, const std::vector<double>& grid,
                   const Profile& p);

inline MeasuredProfile read_measured_profile(const artifact::ArtifactReader& in) {
  MeasuredProfile p;
  p.theta_deg = in.number("direction_deg");
  p.h = in.number("layer_thickness");
  p.window = in.number("window");
  p.period = in.number("width");
  p.x = in.doubles("profile/x");
  p.zz = in.doubles("profile/sigma_zz");
  p.xz = in.doubles("profile/sigma_xz");
  p.se_zz = in.doubles("profile/se_samples_zz");
  p.se_xz = in.doubles("profile/se_samples_xz");
  return p;
}

// The profile as the tables and figures show it: scaled by h, with the error bars over
// samples (all of one length: the schema checks it).
struct ScaledProfile {
  std::vector<double> x_over_h, h_sigma_zz, h_se_zz, h_sigma_xz, h_se_xz;
};
inline ScaledProfile read_scaled_profile(const artifact::ArtifactReader& in) {
  return {.x_over_h = in.doubles("profile/x_over_h"), .h_sigma_zz = in.doubles("profile/h_sigma_zz"),
          .h_se_zz = in.doubles("profile/h_se_zz"), .h_sigma_xz = in.doubles("profile/h_sigma_xz"),
          .h_se_xz = in.doubles("profile/h_se_xz")};
}

// The per-sample rows (sample x grid point) of sigma_zz / F0 and sigma_xz / F0.
struct SampleRows {
  std::vector<double> sigma_zz, sigma_xz;
};
inline SampleRows read_sample_rows(const artifact::ArtifactReader& in) {
  return {.sigma_zz = in.doubles("samples/sigma_zz"), .sigma_xz = in.doubles("samples/sigma_xz")};
}

// The sample number of each per-sample row.
inline std::vector<std::int64_t> read_sample_numbers(const artifact::ArtifactReader& in) {
  return in.int64s("samples/sample");
}

struct ProfileForFit {
  std::string preparation;
  std::string errors;  // what the error bars are: "samples", or "overloads" (fewer than two samples)
  SampledProfile sampled;
};

// With fewer than two samples there is no spread between samples: the error bars fall back
// to the spread between overloads (treated as independent), and `errors` says so.
inline ProfileForFit read_profile_for_fit(const std::filesystem::path& path) {
  const auto in = gsr::formats::open(path, artifact::kProfileType);
  ProfileForFit r;
  r.preparation = in.choice("preparation", kPreparations);
  SampledProfile& sp = r.sampled;
  sp.profile = read_measured_profile(in);
  MeasuredProfile& p = sp.profile;
  r.errors = "samples";
  if (std::all_of(p.se_zz.begin(), p.se_zz.end(), [](double v) { return v == 0.0; })) {
    p.se_zz = in.doubles("profile/se_overloads_zz");
    p.se_xz = in.doubles("profile/se_overloads_xz");
    r.errors = "overloads";
  }
  const auto zz = in.doubles("samples/sigma_zz"), xz = in.doubles("samples/sigma_xz");
  const auto counts = in.uint64s("samples/overloads");
  sp.sample_number = in.int64s("samples/sample");
  if (sp.sample_number.size() != counts.size())
    throw Error::input("datasets of different lengths", {.file = path.string(), .key = "samples/sample",
                                                         .value = std::to_string(sp.sample_number.size()),
                                                         .expected = std::to_string(counts.size()) + " (as samples/overloads)"});
  const std::size_t g = p.x.size();
  for (std::size_t s = 0; s < counts.size(); ++s) {
    sp.sample_zz.emplace_back(zz.begin() + s * g, zz.begin() + (s + 1) * g);
    sp.sample_xz.emplace_back(xz.begin() + s * g, xz.begin() + (s + 1) * g);
    sp.sample_weight.push_back(static_cast<double>(counts[s]));
  }
  return r;
}

// The profiles of one preparation that elastic-fit fits together, and per profile what its
// error bars are; profiles of different preparations are a bad-input error.
struct ProfilesForFit {
  std::string preparation;
  std::vector<SampledProfile> sampled;
  std::vector<std::string> errors;
};
inline ProfilesForFit read_profiles_for_fit(const std::vector<std::filesystem::path>& paths) {
  ProfilesForFit r;
  for (const auto& path : paths) {
    ProfileForFit in = read_profile_for_fit(path);
    if (r.preparation.empty()) r.preparation = in.preparation;
    if (in.preparation != r.preparation)
      throw Error::input("profiles of different preparations",
                         {.file = path.string(), .key = "preparation", .value = in.preparation, .expected = r.preparation});
    r.sampled.push_back(std::move(in.sampled));
    r.errors.push_back(in.errors);
  }
  return r;
}

}  // namespace gsr::analysis
