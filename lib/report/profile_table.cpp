#include "report/profile_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

#include "artifact/reader.hpp"
#include "artifact/types.hpp"
#include "core/error.hpp"
#include "core/params.hpp"
#include "core/workflow.hpp"
#include "formats/fit_artifact.hpp"
#include "formats/profile_artifact.hpp"
#include "formats/schemas.hpp"

namespace gsr::report {

namespace {

// The theory curves of a fit.h5 as <prep>-fit-<dir>.dat (x/h, joint h sigma_zz, h sigma_xz,
// vertical-fit h sigma_zz, h sigma_xz, then nu of the joint and the vertical fit) and its
// rows of the fit table; the tables go into `tables` (file name -> text).
std::string fit_tables(const gsr::artifact::ArtifactReader& in, std::map<std::string, std::string>& tables) {
  const gsr::analysis::FitArtifact fit = gsr::analysis::read_fit(in);
  const std::string& prep = fit.preparation;
  const bool has_vertical = fit.vertical.has_value();
  // Every load direction of the fit: those with a joint-fit curve.
  const std::vector<std::string> dirs = gsr::analysis::fit_curve_directions(in, "joint");
  for (const std::string& dir : dirs) {
    const gsr::analysis::FitCurve joint = *gsr::analysis::read_fit_curve(in, "joint", dir);
    const auto &x = joint.x_over_h, &zz = joint.h_sigma_zz, &xz = joint.h_sigma_xz;
    std::vector<double> vzz(x.size(), NAN), vxz(x.size(), NAN);
    if (has_vertical) {
      const auto vertical = gsr::analysis::read_fit_curve(in, "vertical", dir);
      if (!vertical)
        throw gsr::Error::input("a vertical fit without its curve", {.file = in.path().string(),
                                                                     .key = gsr::analysis::fit_curve_group("vertical", dir) + "x_over_h",
                                                                     .expected = "the curve of every direction"});
      vzz = vertical->h_sigma_zz;
      vxz = vertical->h_sigma_xz;
    }
    // The fitted nu ride along in two constant columns, for the figures' legends.
    const double nu_joint = fit.joint.nu, nu_vertical = has_vertical ? fit.vertical->nu : NAN;
    std::string table = "# " + prep + ", load " + dir +
                        ": x/h  joint-fit h*sigma_zz/F0, h*sigma_xz/F0  vertical-fit zz, xz  nu joint, vertical\n";
    char line[200];
    for (std::size_t k = 0; k < x.size(); ++k) {
      std::snprintf(line, sizeof line, "%.6g %.6g %.6g %.6g %.6g %.4g %.4g\n", x[k], zz[k], xz[k], vzz[k], vxz[k],
                    nu_joint, nu_vertical);
      table += line;
    }
    tables[prep + "-fit-" + dir + ".dat"] = table;
  }
  std::string rows;
  const auto add_row = [&](const std::string& name, const gsr::analysis::IsotropicFitRecord& f) {
    char line[240];
    std::snprintf(line, sizeof line, "| %s | %s | %.3f | %.3f | %.3f | %.3f | %.2f | %llu |\n", prep.c_str(), name.c_str(),
                  f.nu, f.se_curvature, f.se_bootstrap, f.nu_2d, f.chi2_per_dof, (unsigned long long)f.points);
    rows += line;
  };
  if (fit.vertical) add_row("vertical", *fit.vertical);
  add_row("joint", fit.joint);
  return rows;
}

}  // namespace

ProfileTables profile_tables(const std::vector<std::filesystem::path>& inputs) {
  ProfileTables result;
  std::ostringstream out;
  std::map<std::string, std::string>& tables = result.tables;
  out << "| preparation | load | overloads used | excluded | h | l | max h sigma_zz/F0 | max |h sigma_xz/F0| |\n"
         "|---|---|---|---|---|---|---|---|\n";
  std::string fits;
  for (const auto& path : inputs) {
    // Read and verified once; the format decides which table it feeds.
    const auto in = gsr::formats::open_any(path);
    const bool fit = in.format() == gsr::artifact::kFitType.format;
    if ((!fit && in.format() != gsr::artifact::kProfileType.format) || in.format_version() != 1)
      throw gsr::Error::input("not a profile or fit artifact",
                              {.file = path.string(), .key = "format", .value = in.format(),
                               .expected = "gsr.profile or gsr.fit, version 1"});
    if (fit) {
      fits += fit_tables(in, tables);
      continue;
    }
    const auto scaled = gsr::analysis::read_scaled_profile(in);
    const auto &x = scaled.x_over_h, &zz = scaled.h_sigma_zz, &ezz = scaled.h_se_zz, &xz = scaled.h_sigma_xz,
               &exz = scaled.h_se_xz;
    const std::string prep = in.choice("preparation", gsr::kPreparations);
    const std::string dir = gsr::direction_tag(in.number("direction_deg"));
    // The header says what the error bars are over: the figures quote it.
    char line[240];
    std::snprintf(line, sizeof line, "# %s, load %s, %llu samples, %llu overloads (%llu excluded), window %.2f:", prep.c_str(),
                  dir.c_str(), (unsigned long long)in.unsigned_integer("samples"),
                  (unsigned long long)in.unsigned_integer("overloads"),
                  (unsigned long long)in.unsigned_integer("overloads_excluded"), in.number("window"));
    // One sample gives no error over samples (the artifact's 0): nan, which gnuplot draws as no bar.
    const bool one_sample = in.unsigned_integer("samples") < 2;
    const double none = std::numeric_limits<double>::quiet_NaN();
    std::string table = std::string(line) + " x/h  h*sigma_zz/F0  se  h*sigma_xz/F0  se (standard error over samples" +
                        (one_sample ? "; nan: one sample gives none" : "") + ")\n";
    for (std::size_t k = 0; k < x.size(); ++k) {
      std::snprintf(line, sizeof line, "%.6g %.6g %.6g %.6g %.6g\n", x[k], zz[k], one_sample ? none : ezz[k], xz[k],
                    one_sample ? none : exz[k]);
      table += line;
    }
    tables[prep + "-" + dir + ".dat"] = table;
    double xz_max = 0.0;
    for (double v : xz) xz_max = std::max(xz_max, std::abs(v));
    std::snprintf(line, sizeof line, "| %s | %s | %llu | %llu | %.2f | %.2f | %.3f | %.3f |\n", prep.c_str(),
                  dir.c_str(), (unsigned long long)in.unsigned_integer("overloads"),
                  (unsigned long long)in.unsigned_integer("overloads_excluded"), in.number("layer_thickness"),
                  in.number("window"), *std::max_element(zz.begin(), zz.end()), xz_max);
    out << line;
  }
  if (!fits.empty())
    out << "\n| preparation | fit | nu (plane strain) | +- curvature | +- bootstrap | nu_2d | chi2/dof | points |\n"
           "|---|---|---|---|---|---|---|---|\n"
        << fits;
  result.summary = out.str();
  return result;
}

}  // namespace gsr::report
