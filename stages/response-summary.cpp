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
  const gsr::response::Figure7Data f = gsr::response::read_figure7(in);
  const double width = f.width;
  const double shift = 0.5 * width - f.load_x;
  const auto centred = [&](double x) {
    const double u = x + shift;
    return u - width * std::floor(u / width);
  };
  std::string text = "# x_i y_i dx dy (f_n after - before)/F0   -- figure 7 data of " + source +
                     ", the load grain moved to x = W/2\n";
  char line[200];
  for (std::size_t k = 0; k < f.x_i.size(); ++k) {
    std::snprintf(line, sizeof line, "%.6g %.6g %.6g %.6g %.6g\n", centred(f.x_i[k]), f.y_i[k], f.x_j[k] - f.x_i[k],
                  f.y_j[k] - f.y_i[k], (f.f_n_after[k] - f.f_n_before[k]) / f.force);
    text += line;
  }
  const double angle = f.direction_deg * (gsr::dem::pi / 180.0);
  const double length = 4.0 * f.mean_diameter;
  const double dx = length * gsr::det::sin(angle), dy = -length * gsr::det::cos(angle);
  std::snprintf(line, sizeof line, "\n\n# the applied force F0: tail x y, dx dy\n%.6g %.6g %.6g %.6g\n",
                centred(f.load_x) - dx, f.load_y - dy, dx, dy);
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
      const gsr::response::ResponseAudit a = gsr::response::read_response_audit(in);
      const double w = a.mean_grain_weight, f0 = a.force;
      const std::string name = path.parent_path().filename().string() + "/" + path.filename().string();
      for (std::size_t k = 0; k < a.linear.size(); ++k)
        std::printf("%-28s %5.2f %6.1f %4zu %4llu %4llu %4llu %4llu %9.2e %5llu %7llu %9.1e %9.1e %6d %llu/%llu/%llu\n", name.c_str(),
                    f0 / w, a.direction_deg, k, (unsigned long long)a.contacts_made[k],
                    (unsigned long long)a.contacts_broken[k], (unsigned long long)a.network_gained[k],
                    (unsigned long long)a.network_lost[k], a.largest_changed_force[k] / w,
                    (unsigned long long)a.sliding_contacts[k], (unsigned long long)(a.ramp_steps[k] + a.relaxation_steps[k]),
                    (a.sum_delta_fx[k] - a.force_x[k]) / f0, (a.sum_delta_fy[k] - a.force_y[k]) / f0, int(a.linear[k]),
                    (unsigned long long)a.polish_opened[k], (unsigned long long)a.polish_at_coulomb[k],
                    (unsigned long long)a.polish_new_overlaps[k]);
      std::printf("# %s: linearity check %.3e (tolerance %.3e), %llu of %zu load points left the linear regime\n",
                  name.c_str(), a.linearity_relative_difference, a.linearity_tolerance,
                  (unsigned long long)a.nonlinear_count, a.linear.size());
      for (const auto& d : a.dynamic_audit)  // static method with its dynamic audit
        std::printf("# %s: dynamic audit of load point %llu: differs by %.3e, made %llu, broken %llu, sliding %llu, linear %d\n",
                    name.c_str(), (unsigned long long)d.load_point, d.relative_difference,
                    (unsigned long long)d.contacts_made, (unsigned long long)d.contacts_broken,
                    (unsigned long long)d.sliding_contacts, int(d.linear));
    }
  });
}
