// profile-table: the response profiles (profile-<dir>.h5 files, --in ...) as text tables
// for gnuplot, <out>/<preparation>-<dir>.dat with columns
//   x/h  h sigma_zz/F0  error  h sigma_xz/F0  error   (errors: standard error over samples)
// and a Markdown summary (overload counts, h, l, the sigma_xz extrema) on stdout.
#include <algorithm>
#include <cstdio>
#include <iostream>

#include "artifact/reader.hpp"
#include "core/files.hpp"
#include "core/params.hpp"
#include "core/workflow.hpp"
#include "stage/scaffold.hpp"

int main(int argc, char** argv) {
  const gsr::stage::Spec spec{.name = "profile-table",
                              .summary = "gnuplot tables and a summary of profile-<dir>.h5 files",
                              .inputs_help = "profile-<dir>.h5 files",
                              .min_inputs = 1,
                              .needs_params = false};
  return gsr::stage::run(argc, argv, spec, [](gsr::stage::Context& ctx) {
    std::cout << "| preparation | load | overloads used | excluded | h | l | max h sigma_zz/F0 | max |h sigma_xz/F0| |\n"
                 "|---|---|---|---|---|---|---|---|\n";
    for (const auto& path : ctx.inputs) {
      const auto in = gsr::artifact::ArtifactReader::open(path, {"gsr.profile", 1});
      const auto x = in.doubles("profile/x_over_h"), zz = in.doubles("profile/h_sigma_zz"),
                 ezz = in.doubles("profile/h_se_zz"), xz = in.doubles("profile/h_sigma_xz"),
                 exz = in.doubles("profile/h_se_xz");
      const std::string prep = in.text("preparation");
      const std::string dir = gsr::direction_tag(in.number("direction_deg"));
      std::string table = "# " + prep + ", load " + dir + ": x/h  h*sigma_zz/F0  se  h*sigma_xz/F0  se\n";
      char line[160];
      for (std::size_t k = 0; k < x.size(); ++k) {
        std::snprintf(line, sizeof line, "%.6g %.6g %.6g %.6g %.6g\n", x[k], zz[k], ezz[k], xz[k], exz[k]);
        table += line;
      }
      gsr::write_text_if_changed(ctx.output / (prep + "-" + dir + ".dat"), table);
      double xz_max = 0.0;
      for (double v : xz) xz_max = std::max(xz_max, std::abs(v));
      std::snprintf(line, sizeof line, "| %s | %s | %llu | %llu | %.2f | %.2f | %.3f | %.3f |\n", prep.c_str(),
                    dir.c_str(), (unsigned long long)in.unsigned_integer("overloads"),
                    (unsigned long long)in.unsigned_integer("overloads_excluded"), in.number("layer_thickness"),
                    in.number("window"), *std::max_element(zz.begin(), zz.end()), xz_max);
      std::cout << line;
    }
  });
}
