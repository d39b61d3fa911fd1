#include "formats/schemas.hpp"
#include "artifact/types.hpp"
#include "report/packing_table.hpp"

#include <array>
#include <cmath>
#include <cstdio>

#include "artifact/reader.hpp"
#include "analysis/uncertainty.hpp"
#include "core/error.hpp"
#include "equilibrium/microstructure_output.hpp"
#include "formats/engine_artifact.hpp"
#include "formats/packing_artifact.hpp"
#include "core/workflow.hpp"
#include "report/paper_values.hpp"

namespace gsr::report {
namespace {

std::string format(const MeanError& m, const char* spec) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, spec, m.mean, m.error);
  return buffer;
}

}  // namespace

MeanError mean_error(const std::vector<double>& values) {
  MeanError m;
  if (values.empty()) return m;
  for (double v : values) m.mean += v;
  m.mean /= static_cast<double>(values.size());
  m.error = std::nan("");
  if (values.size() > 1) {
    double ss = 0.0;
    for (double v : values) ss += (v - m.mean) * (v - m.mean);
    const double n = static_cast<double>(values.size());
    // The calibrated error of a mean (analysis/uncertainty.hpp): s / sqrt(n) times
    // sqrt((n - 1) / (n - 3)); NaN below 4 samples.
    m.error = std::sqrt(ss / (n - 1.0) / n) * analysis::mean_error_factor(values.size());
  }
  return m;
}

std::map<std::string, PreparationSummary> summarize_packings(const std::vector<std::filesystem::path>& packings) {
  struct Columns {
    std::vector<double> phi, z, h, steps, a2, a4;
    std::vector<std::vector<double>> contact, force;  // [bin][sample]
    std::vector<double> angles;
  };
  std::map<std::string, Columns> columns;
  for (const auto& path : packings) {
    const auto in = gsr::formats::open(path, artifact::kPackingType);
    Columns& c = columns[in.choice("preparation", gsr::kPreparations)];
    const equilibrium::PackingMicrostructure m = equilibrium::read_microstructure(in);
    c.phi.push_back(m.phi_bulk);
    c.z.push_back(m.z_all);
    c.h.push_back(m.h);
    c.steps.push_back(static_cast<double>(in.unsigned_integer("steps_to_equilibrium")));
    c.a2.push_back(m.a2);
    c.a4.push_back(m.a4);
    const auto& angles = m.angle_bin_centers;
    const auto &contact = m.contact_angle_density, &force = m.force_angle_density;
    if (c.angles.empty()) {
      c.angles = angles;
      c.contact.resize(angles.size());
      c.force.resize(angles.size());
    }
    if (angles != c.angles)
      throw Error::input("angle bins differ between packings", {.file = path.string(), .key = "microstructure/angle_bin_centers"});
    for (std::size_t k = 0; k < angles.size(); ++k) {
      c.contact[k].push_back(contact[k]);
      c.force[k].push_back(force[k]);
    }
  }
  std::map<std::string, PreparationSummary> out;
  for (const auto& [prep, c] : columns) {
    PreparationSummary s;
    s.preparation = prep;
    s.samples = c.phi.size();
    s.phi = mean_error(c.phi);
    s.z = mean_error(c.z);
    s.h = mean_error(c.h);
    s.steps = mean_error(c.steps);
    s.a2 = mean_error(c.a2);
    s.a4 = mean_error(c.a4);
    s.angles_deg = c.angles;
    for (std::size_t k = 0; k < c.angles.size(); ++k) {
      s.contact_angle_density.push_back(mean_error(c.contact[k]));
      s.force_angle_density.push_back(mean_error(c.force[k]));
    }
    out[prep] = s;
  }
  return out;
}

std::string markdown_table(const std::map<std::string, PreparationSummary>& summaries) {
  std::string text =
      "| preparation | samples | phi_bulk | phi (paper) | Z | Z (paper) | h | steps to equilibrium | a2 | a4 |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [prep, s] : summaries) {
    const PaperPreparationValues paper = paper_values(prep);
    text += "| " + prep + " | " + std::to_string(s.samples) + " | " + format(s.phi, "%.4f +- %.4f") + " | " +
            paper.phi + " | " + format(s.z, "%.3f +- %.3f") + " | " + paper.z + " | " + format(s.h, "%.2f +- %.2f") +
            " | " + format(s.steps, "%.3g +- %.2g") + " | " + format(s.a2, "%.3f +- %.3f") + " | " +
            format(s.a4, "%.3f +- %.3f") + " |\n";
  }
  return text;
}

std::string angle_table(const PreparationSummary& s) {
  std::string text = "# angle_deg contact_density error force_density error  (" + s.preparation + ", " +
                     std::to_string(s.samples) + " samples; densities per radian, isotropic = 1/pi)\n";
  char line[160];
  for (std::size_t k = 0; k <= s.angles_deg.size() && !s.angles_deg.empty(); ++k) {
    const std::size_t b = k % s.angles_deg.size();
    const double angle = k == s.angles_deg.size() ? 180.0 : s.angles_deg[b];
    std::snprintf(line, sizeof line, "%.1f %.6f %.6f %.6f %.6f\n", angle, s.contact_angle_density[b].mean,
                  s.contact_angle_density[b].error, s.force_angle_density[b].mean, s.force_angle_density[b].error);
    text += line;
  }
  return text;
}

std::string band_table(const std::vector<std::filesystem::path>& packings, int bands) {
  // prep -> band -> column (phi, z, a2, a4, height / h of the band's middle) -> samples
  std::map<std::string, std::vector<std::array<std::vector<double>, 5>>> columns;
  for (const auto& path : packings) {
    const auto in = gsr::formats::open(path, artifact::kPackingType);
    const dem::Engine engine = dem::read_engine(in);
    const analysis::PackingView view = equilibrium::packing_view(engine);
    const auto rows = analysis::band_microstructure(view, bands);
    auto& c = columns[in.choice("preparation", gsr::kPreparations)];
    c.resize(rows.size());
    const double h = rows.back().hi - rows.front().lo;
    for (std::size_t b = 0; b < rows.size(); ++b) {
      c[b][0].push_back(rows[b].phi);
      c[b][1].push_back(rows[b].z);
      c[b][2].push_back(rows[b].a2);
      c[b][3].push_back(rows[b].a4);
      c[b][4].push_back((0.5 * (rows[b].lo + rows[b].hi) - rows.front().lo) / h);
    }
  }
  std::string out = "The layer in " + std::to_string(bands) +
                    " equal height bands from the top of the bottom line to the mean free surface (band 1 the "
                    "lowest; mean +- calibrated standard error over samples).\n\n"
                    "| preparation | band | middle / h | samples | phi | Z | a2 | a4 |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& [prep, by_band] : columns)
    for (std::size_t b = 0; b < by_band.size(); ++b) {
      const auto& c = by_band[b];
      out += "| " + prep + " | " + std::to_string(b + 1) + " | " + format(mean_error(c[4]), "%.2f") + " | " +
             std::to_string(c[0].size()) + " | " + format(mean_error(c[0]), "%.4f +- %.4f") + " | " +
             format(mean_error(c[1]), "%.3f +- %.3f") + " | " + format(mean_error(c[2]), "%.3f +- %.3f") + " | " +
             format(mean_error(c[3]), "%.3f +- %.3f") + " |\n";
    }
  return out;
}

}  // namespace gsr::report
