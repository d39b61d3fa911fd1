#include "formats/profile_artifact.hpp"

namespace gsr::analysis {

void write_profile(artifact::ArtifactWriter& out, const ProfileHeader& header, const std::vector<double>& grid,
                   const Profile& p) {
  const double h = header.layer_thickness;
  out.attribute("preparation", header.preparation);
  out.attribute("direction_deg", header.direction_deg);
  out.attribute("layer_thickness", h);
  out.attribute("mean_diameter", header.mean_diameter);
  out.attribute("window", header.window);
  out.attribute("width", header.width);
  out.attribute("overloads", std::uint64_t{p.overloads});
  out.attribute("overloads_excluded", header.overloads_excluded);
  out.attribute("overloads_total", header.overloads_total);
  out.attribute("samples", std::uint64_t{p.sample_zz.size()});
  out.attribute("nonlinear_included", std::int64_t{header.nonlinear_included ? 1 : 0});
  auto scaled = [&](const std::vector<double>& v) {
    std::vector<double> s(v);
    for (double& e : s) e *= h;
    return s;
  };
  std::vector<double> x_over_h(grid);
  for (double& e : x_over_h) e /= h;
  out.write("profile/x", p.x, "length", "horizontal distance from the load point");
  out.write("profile/x_over_h", x_over_h, "1", "x / h, h = mean layer thickness of the samples");
  out.write("profile/sigma_zz", p.sigma_zz, "1/length", "sigma_zz / F0 (compression positive), mean over overloads");
  out.write("profile/sigma_xz", p.sigma_xz, "1/length", "sigma_xz / F0, mean over overloads");
  out.write("profile/se_samples_zz", p.se_samples_zz, "1/length", "standard error over the per-sample means (the error bar)");
  out.write("profile/se_samples_xz", p.se_samples_xz, "1/length", "standard error over the per-sample means (the error bar)");
  out.write("profile/se_overloads_zz", p.se_overloads_zz, "1/length", "standard error over overloads, as if independent");
  out.write("profile/se_overloads_xz", p.se_overloads_xz, "1/length", "standard error over overloads, as if independent");
  out.write("profile/h_sigma_zz", scaled(p.sigma_zz), "1", "h sigma_zz / F0");
  out.write("profile/h_sigma_xz", scaled(p.sigma_xz), "1", "h sigma_xz / F0");
  out.write("profile/h_se_zz", scaled(p.se_samples_zz), "1", "h x standard error over samples");
  out.write("profile/h_se_xz", scaled(p.se_samples_xz), "1", "h x standard error over samples");
  std::vector<double> per_zz, per_xz;
  std::vector<std::uint64_t> counts(p.sample_overloads.begin(), p.sample_overloads.end());
  std::vector<std::int64_t> kept_samples;
  for (std::size_t index : p.sample_index) kept_samples.push_back(header.sample_numbers[index]);
  for (std::size_t s = 0; s < p.sample_zz.size(); ++s) {
    per_zz.insert(per_zz.end(), p.sample_zz[s].begin(), p.sample_zz[s].end());
    per_xz.insert(per_xz.end(), p.sample_xz[s].begin(), p.sample_xz[s].end());
  }
  const std::vector<std::uint64_t> shape{p.sample_zz.size(), grid.size()};
  out.write<double>("samples/sigma_zz", per_zz, shape, "1/length", "[sample, x] per-sample mean sigma_zz / F0");
  out.write<double>("samples/sigma_xz", per_xz, shape, "1/length", "[sample, x] per-sample mean sigma_xz / F0");
  out.write("samples/overloads", counts, "1", "linear overloads of each sample (samples without any are left out)");
  out.write("samples/sample", kept_samples, "1", "sample number of each row");
}

}  // namespace gsr::analysis
