#include "report/response_table.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "core/det_math.hpp"
#include "dem/state.hpp"
#include "formats/response_artifact.hpp"
#include "formats/schemas.hpp"

namespace gsr::report {

namespace {

// printf into a string.
__attribute__((format(printf, 2, 3))) void append(std::string& out, const char* format, ...) {
  va_list args, again;
  va_start(args, format);
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  std::string line(static_cast<std::size_t>(n) + 1, '\0');
  std::vsnprintf(line.data(), line.size(), format, again);
  va_end(again);
  line.pop_back();
  out += line;
}

}  // namespace

std::string figure7_table(const gsr::artifact::ArtifactReader& in) {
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
  const double length = 4.0 * f.mean_diameter;  // F0's arrow: its tail this far, its head on the grain
  const double dx = length * gsr::det::sin(angle), dy = -length * gsr::det::cos(angle);
  std::snprintf(line, sizeof line, "\n\n# the applied force F0: tail x y, dx dy\n%.6g %.6g %.6g %.6g\n",
                centred(f.load_x) - dx, f.load_y - dy, dx, dy);
  text += line;
  return text;
}

std::string response_summary(const std::vector<std::filesystem::path>& inputs) {
  std::string out;
  append(out, "%-28s %5s %6s %4s %4s %4s %4s %4s %9s %5s %7s %9s %9s %6s %s\n", "file", "F0/w", "dir", "lp", "made",
              "brok", "gain", "lost", "fmax/w", "slid", "steps", "sum_x", "sum_y", "linear", "static:open/at-cap/new");
  for (const auto& path : inputs) {
    const auto in = gsr::formats::open(path, gsr::response::kResponseType);
    const gsr::response::ResponseAudit a = gsr::response::read_response_audit(in);
    const double w = a.mean_grain_weight, f0 = a.force;
    const std::string name = path.parent_path().filename().string() + "/" + path.filename().string();
    for (std::size_t k = 0; k < a.linear.size(); ++k)
      append(out, "%-28s %5.2f %6.1f %4zu %4llu %4llu %4llu %4llu %9.2e %5llu %7llu %9.1e %9.1e %6d %llu/%llu/%llu\n", name.c_str(),
                  f0 / w, a.direction_deg, k, (unsigned long long)a.contacts_made[k],
                  (unsigned long long)a.contacts_broken[k], (unsigned long long)a.network_gained[k],
                  (unsigned long long)a.network_lost[k], a.largest_changed_force[k] / w,
                  (unsigned long long)a.sliding_contacts[k], (unsigned long long)(a.ramp_steps[k] + a.relaxation_steps[k]),
                  (a.sum_delta_fx[k] - a.force_x[k]) / f0, (a.sum_delta_fy[k] - a.force_y[k]) / f0, int(a.linear[k]),
                  (unsigned long long)a.polish_opened[k], (unsigned long long)a.polish_at_coulomb[k],
                  (unsigned long long)a.polish_new_overlaps[k]);
    append(out, "# %s: linearity check %.3e (tolerance %.3e), %llu of %zu load points left the linear regime\n",
                name.c_str(), a.linearity_relative_difference, a.linearity_tolerance,
                (unsigned long long)a.nonlinear_count, a.linear.size());
    for (const auto& d : a.dynamic_audit)  // static method with its dynamic audit
      append(out, "# %s: dynamic audit of load point %llu: differs by %.3e, made %llu, broken %llu, sliding %llu, linear %d\n",
                  name.c_str(), (unsigned long long)d.load_point, d.relative_difference,
                  (unsigned long long)d.contacts_made, (unsigned long long)d.contacts_broken,
                  (unsigned long long)d.sliding_contacts, int(d.linear));
  }
  return out;
}

}  // namespace gsr::report
