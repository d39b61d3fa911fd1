// response-summary: one line per load point of response-<dir>.h5 files (--in ...): the
// linear-regime audit, the sum rules and the steps, as a whitespace table on stdout; for a
// static response with a dynamic audit, one comment line per audited load point.
#include <cmath>
#include <cstdio>

#include "formats/schemas.hpp"
#include "core/det_math.hpp"
#include "core/error.hpp"
#include "core/files.hpp"
#include "dem/state.hpp"
#include "formats/response_artifact.hpp"
#include "stage/scaffold.hpp"

namespace {

// The figure-7 data of one response artifact as a gnuplot table: one line per contact,
// x_i y_i dx dy (segment from centre i to centre j) and the change of its normal force.
// Figure 7's table: block 0, one line per contact of the designated load point (x_i y_i
// dx dy change/F0), x shifted periodically so that the load grain sits at the middle of
// the width (as in the paper's figure); block 1, the arrow of the applied force F0 (tail
// 4 mean diameters away, head on the load grain).
void write_figure7(const gsr::artifact::ArtifactReader& in, const std::filesystem::path& file) {
  const std::string source = in.path().parent_path().filename().string() + "/" + in.path().filename().string();
  const auto xi = in.doubles("figure7/x_i"), yi = in.doubles("figure7/y_i"), xj = in.doubles("figure7/x_j"),
             yj = in.doubles("figure7/y_j"), fn0 = in.doubles("figure7/f_n_before"),
             fn1 = in.doubles("figure7/f_n_after");
  const double f0 = in.number("force"), width = in.number("width");
  const auto point = in.unsigned_integer("figure7_load_point");
  const auto load_x = in.doubles("load_points/x"), load_y = in.doubles("load_points/y");
  if (point >= load_x.size() || point >= load_y.size())
    throw gsr::Error::input("no such load point", {.file = in.path().string(), .key = "figure7_load_point",
                                                   .value = std::to_string(point),
                                                   .expected = "below " + std::to_string(load_x.size())});
  const double shift = 0.5 * width - load_x[point];
  const auto centred = [&](double x) {
    const double u = x + shift;
    return u - width * std::floor(u / width);
  };
  std::string text = "# x_i y_i dx dy (f_n after - before)/F0   -- figure 7 data of " + source +
                     ", the load grain moved to x = W/2\n";
  char line[200];
  for (std::size_t k = 0; k < xi.size(); ++k) {
    std::snprintf(line, sizeof line, "%.6g %.6g %.6g %.6g %.6g\n", centred(xi[k]), yi[k], xj[k] - xi[k], yj[k] - yi[k],
                  (fn1[k] - fn0[k]) / f0);
    text += line;
  }
  const double angle = in.number("direction_deg") * (gsr::dem::pi / 180.0);
  const double length = 4.0 * in.number("mean_diameter");
  const double dx = length * gsr::det::sin(angle), dy = -length * gsr::det::cos(angle);
  std::snprintf(line, sizeof line, "\n\n# the applied force F0: tail x y, dx dy\n%.6g %.6g %.6g %.6g\n",
                centred(load_x[point]) - dx, load_y[point] - dy, dx, dy);
  text += line;
  gsr::write_text(file, text);
}

}  // namespace

int main(int argc, char** argv) {
  std::string figure7;
  const gsr::stage::Spec spec{.name = "response-summary",
                              .summary = "audit and sum rules of response-<dir>.h5 files, one line per load point",
                              .inputs_help = "response-<dir>.h5 files",
                              .min_inputs = 1,
                              .needs_params = false,
                              .needs_output = false,
                              .add_options = [&](auto& o) {
                                o.add_options()("figure7", gsr::stage::po::value(&figure7),
                                                "also write the contact-force changes of the first input "
                                                "(its figure-7 load point) to this gnuplot table");
                              },
      .example = "response-summary --in runs/quick/*/s0*/response-*.h5"};
  return gsr::stage::run(argc, argv, spec, [&](gsr::stage::Context& ctx) {
    if (!figure7.empty()) ctx.check_output_path(figure7, "--figure7");
    if (!figure7.empty())
      write_figure7(gsr::formats::open(ctx.inputs[0], gsr::response::kResponseType), figure7);
    std::printf("%-28s %5s %6s %4s %4s %4s %4s %4s %9s %5s %7s %9s %9s %6s %s\n", "file", "F0/w", "dir", "lp", "made",
                "brok", "gain", "lost", "fmax/w", "slid", "steps", "sum_x", "sum_y", "linear", "static:open/at-cap/new");
    for (const auto& path : ctx.inputs) {
      const auto in = gsr::formats::open(path, gsr::response::kResponseType);
      const double w = in.number("mean_grain_weight"), f0 = in.number("force");
      const auto made = in.uint64s("load_points/contacts_made"), broken = in.uint64s("load_points/contacts_broken");
      const auto gained = in.uint64s("load_points/network_gained"), lost = in.uint64s("load_points/network_lost");
      const auto fmax = in.doubles("load_points/largest_changed_force");
      const auto slid = in.uint64s("load_points/sliding_contacts");
      const auto ramp = in.uint64s("load_points/ramp_steps"), relax = in.uint64s("load_points/relaxation_steps");
      const auto fx = in.doubles("load_points/force_x"), fy = in.doubles("load_points/force_y");
      const auto sx = in.doubles("response/sum_delta_fx"), sy = in.doubles("response/sum_delta_fy");
      const auto linear = in.uint8s("load_points/linear");
      const auto opened = in.uint64s("load_points/polish_opened"), coulomb = in.uint64s("load_points/polish_at_coulomb");
      const auto overlaps = in.uint64s("load_points/polish_new_overlaps");
      const std::string name = path.parent_path().filename().string() + "/" + path.filename().string();
      for (std::size_t k = 0; k < linear.size(); ++k)
        std::printf("%-28s %5.2f %6.1f %4zu %4llu %4llu %4llu %4llu %9.2e %5llu %7llu %9.1e %9.1e %6d %llu/%llu/%llu\n", name.c_str(),
                    f0 / w, in.number("direction_deg"), k, (unsigned long long)made[k], (unsigned long long)broken[k],
                    (unsigned long long)gained[k], (unsigned long long)lost[k], fmax[k] / w,
                    (unsigned long long)slid[k], (unsigned long long)(ramp[k] + relax[k]), (sx[k] - fx[k]) / f0,
                    (sy[k] - fy[k]) / f0, int(linear[k]), (unsigned long long)opened[k],
                    (unsigned long long)coulomb[k], (unsigned long long)overlaps[k]);
      std::printf("# %s: linearity check %.3e (tolerance %.3e), %llu of %zu load points left the linear regime\n",
                  name.c_str(), in.number("linearity_relative_difference"), in.number("linearity_tolerance"),
                  (unsigned long long)in.unsigned_integer("nonlinear_count"), linear.size());
      if (in.has("dynamic_audit/load_point")) {  // static method with its dynamic audit
        const auto point = in.uint64s("dynamic_audit/load_point");
        const auto diff = in.doubles("dynamic_audit/relative_difference");
        const auto d_linear = in.uint8s("dynamic_audit/linear");
        const auto d_made = in.uint64s("dynamic_audit/contacts_made"), d_broken = in.uint64s("dynamic_audit/contacts_broken");
        const auto d_slid = in.uint64s("dynamic_audit/sliding_contacts");
        for (std::size_t k = 0; k < point.size() && k < diff.size() && k < d_linear.size() && k < d_made.size() &&
                                k < d_broken.size() && k < d_slid.size();
             ++k)
          std::printf("# %s: dynamic audit of load point %llu: differs by %.3e, made %llu, broken %llu, sliding %llu, linear %d\n",
                      name.c_str(), (unsigned long long)point[k], diff[k], (unsigned long long)d_made[k],
                      (unsigned long long)d_broken[k], (unsigned long long)d_slid[k], int(d_linear[k]));
      }
    }
  });
}
