#include "report/periodic_cell_table.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "report/packing_table.hpp"

namespace gsr::report {

namespace {

// The constants of one measurement, in the table's units.
struct Constants {
  double c11, c13, c31, c33, c55;
};

// The five measurements of a row, in the table's order, with their names.
std::vector<std::pair<const char*, Constants>> measurements(const response::ClampTest& t) {
  const auto whole = [](const response::NetworkStiffness& k) { return Constants{k.c11, k.c13, k.c31, k.c33, k.c55}; };
  const auto band = [](const response::BandStiffness& k) { return Constants{k.c11, k.c13, k.c31, k.c33, k.c55}; };
  return {{"layer, imposed strain", whole(t.layer)},
          {"layer, own strain", band(t.layer_band)},
          {"cell, periodic", {t.cell.c11, t.cell.c13, t.cell.c31, t.cell.c33, t.cell.c55}},
          {"cell slab, imposed strain", whole(t.cell_slab)},
          {"cell slab, own strain", band(t.cell_slab_band)}};
}

// "mean +- error", the mean in `format` and the error in `error_format` (default: the same).
std::string mean_se(const std::vector<double>& v, const char* format, const char* error_format = nullptr) {
  const MeanError m = mean_error(v);
  char a[32], b[32];
  std::snprintf(a, sizeof a, format, m.mean);
  if (v.size() < 4 || !std::isfinite(m.error)) return a;
  std::snprintf(b, sizeof b, error_format ? error_format : format, m.error);
  return std::string(a) + " +- " + b;
}

// Whether (C31 - C13) / C33 is told apart from 0: beyond 2 calibrated errors.
std::string asymmetry_verdict(const std::vector<double>& v) {
  const MeanError m = mean_error(v);
  if (v.size() < 4 || !std::isfinite(m.error) || !(m.error > 0.0)) return "no error (fewer than 4 samples)";
  const double pulls = std::round(10.0 * m.mean / m.error) / 10.0;
  char s[96];
  std::snprintf(s, sizeof s, "%s (%+.1f errors)", std::fabs(pulls) > 2.0 ? (pulls < 0 ? "C31 < C13" : "C31 > C13")
                                                                          : "C31 = C13 within 2 errors", pulls);
  return s;
}

}  // namespace

std::string periodic_cell_table(const std::vector<ClampTestRow>& rows) {
  std::ostringstream out;
  const bool frictional = !rows.empty() && rows.front().test.frictional_cell;
  out << "The layer and a gravity-free cell periodic in x and y made of its mobile grains (compressed "
      << (frictional ? "with the layer's friction" : "without friction")
      << " to P / 2, P the layer's weight per unit width, its rattlers removed; the layer's contact law), each measured with "
         "clamps 3 mean diameters thick and the stress 2 mean diameters inside them (response/periodic_cell.hpp). "
         "\"Imposed strain\": the stress of the measured slab against the strain imposed; \"own strain\": against "
         "the affine fit of its grains' displacements; \"periodic\": the whole cell deformed homogeneously, no "
         "clamps. C33 in units of P.\n\n";
  out << "| sample | measurement | C33 / P | C11/C33 | C13/C33 | C31/C33 | (C31 - C13)/C33 | C55/C33 |\n"
         "|---|---|---|---|---|---|---|---|\n";
  // prep -> measurement -> the columns over samples: C33 / P, C11, C13, C31, C31 - C13, C55 (over C33)
  std::map<std::string, std::map<std::string, std::vector<std::vector<double>>>> columns;
  std::vector<std::string> order;
  for (const ClampTestRow& r : rows) {
    for (const auto& [name, c] : measurements(r.test)) {
      const std::vector<double> v{c.c33 / r.test.unit, c.c11 / c.c33, c.c13 / c.c33, c.c31 / c.c33,
                                  (c.c31 - c.c13) / c.c33, c.c55 / c.c33};
      char line[320];
      std::snprintf(line, sizeof line, "| %s %s | %s | %.1f | %.3f | %.3f | %.3f | %+.5f | %.3f |\n",
                    r.preparation.c_str(), r.sample.c_str(), name, v[0], v[1], v[2], v[3], v[4], v[5]);
      out << line;
      auto& col = columns[r.preparation][name];
      col.resize(v.size());
      for (std::size_t k = 0; k < v.size(); ++k) col[k].push_back(v[k]);
    }
  }
  out << "\nThe periodic cells without their rattlers (discs with fewer than " << (frictional ? 2 : 3)
      << " contacts, removed; the polish "
         "counts are the largest over the periodic measurements).\n\n"
         "| sample | discs | rattlers removed | solid fraction | Z | pressure / P | polish iterations | at Coulomb | opened |\n"
         "|---|---|---|---|---|---|---|---|---|\n";
  for (const ClampTestRow& r : rows) {
    const response::CellStiffness& c = r.test.cell;
    char line[240];
    std::snprintf(line, sizeof line, "| %s %s | %zu | %zu | %.4f | %.3f | %.4f | %d | %zu | %zu |\n", r.preparation.c_str(),
                  r.sample.c_str(), r.test.cell_discs, r.test.cell_rattlers_removed, r.test.cell_solid_fraction, c.z,
                  c.pressure / r.test.unit, c.max_iterations, c.max_at_coulomb, c.max_opened);
    out << line;
  }
  if (frictional) {
    std::string redrawn;
    for (const ClampTestRow& r : rows)
      if (r.test.cell_redraws > 0)
        redrawn += (redrawn.empty() ? "" : ", ") + r.preparation + " " + r.sample + " (" + std::to_string(r.test.cell_redraws) + ")";
    out << "\nCells drawn again from another random start because their static network was singular under a "
           "measuring strain (a disc or a group left free): "
        << (redrawn.empty() ? "none" : redrawn) << ".\n";
  }
  out << "\nPer preparation and measurement, mean +- calibrated standard error over samples "
         "(s / sqrt(n) times sqrt((n - 1) / (n - 3)), docs/error-calibration.md); (C31 - C13) / C33 is told "
         "apart from 0 beyond 2 errors.\n\n"
         "| preparation | measurement | samples | C33 / P | C11/C33 | C13/C33 | C31/C33 | (C31 - C13)/C33 | C13 against C31 |\n"
         "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [prep, by_name] : columns)
    for (const auto& [name, c] : measurements(rows.front().test)) {
      (void)c;
      const auto& col = by_name.at(name);
      out << "| " << prep << " | " << name << " | " << col[0].size() << " | " << mean_se(col[0], "%.1f") << " | "
          << mean_se(col[1], "%.3f") << " | " << mean_se(col[2], "%.3f") << " | " << mean_se(col[3], "%.3f") << " | "
          << mean_se(col[4], "%+.5f", "%.5f") << " | " << asymmetry_verdict(col[4]) << " |\n";
    }
  return out.str();
}

}  // namespace gsr::report
