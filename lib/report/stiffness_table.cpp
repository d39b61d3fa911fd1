#include "formats/schemas.hpp"
#include "report/stiffness_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "analysis/orthotropic_fit.hpp"
#include "artifact/reader.hpp"
#include "artifact/types.hpp"
#include "core/error.hpp"
#include "core/workflow.hpp"
#include "formats/stiffness_artifact.hpp"
#include "formats/profile_artifact.hpp"
#include "report/graded_table.hpp"
#include "report/packing_table.hpp"

namespace gsr::report {

namespace {

// "mean +- standard error" over samples (the mean alone for one sample).
std::string mean_se(const std::vector<double>& v) {
  const MeanError m = mean_error(v);
  char s[64];
  if (v.size() > 1) std::snprintf(s, sizeof s, "%.3f +- %.3f", m.mean, m.error);
  else std::snprintf(s, sizeof s, "%.3f", m.mean);
  return s;
}

// The row name of a record (not the path: the table is pinned).
std::string row_name(const gsr::response::StiffnessRecord& r) { return r.preparation + " " + gsr::sample_tag(r.sample); }

// A stiffness artifact as the tables read it, with the mode the table needs: the whole layer
// and its halves (bands = 0), or a profile of `bands` bands.
gsr::response::StiffnessRecord read_record(const gsr::artifact::ArtifactReader& in, int bands) {
  gsr::response::StiffnessRecord r = gsr::response::read_stiffness(in);
  if (r.measured.bands != bands)
    throw gsr::Error::input("a stiffness artifact of another kind",
                            {.file = in.path().string(), .key = "attribute 'bands'",
                             .value = std::to_string(r.measured.bands),
                             .expected = bands == 0 ? "0 (the whole layer and its halves)"
                                                    : "the first input's band count " + std::to_string(bands)});
  return r;
}

}  // namespace

std::string stiffness_table(const std::vector<std::filesystem::path>& inputs,
                            const std::function<void(const std::string&)>& warn) {
  std::ostringstream out;
  std::map<std::string, std::vector<std::vector<double>>> ratios;  // prep -> [C11, C13, C55, C31] / C33
  std::map<std::string, std::vector<gsr::analysis::MeasuredProfile>> profiles;
  std::string by_depth;  // rows of the lower and upper halves
  std::map<std::string, std::map<std::string, std::vector<std::vector<double>>>> halves;  // prep -> half -> ratios
  out << "| sample | C33 / P | C11/C33 | C13/C33 | C31/C33 | C55/C33 | free grains | measured contacts | "
               "polish iterations | at Coulomb | opened |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& path : inputs) {
    const auto in = gsr::formats::open_any(path);
    if (in.format() == gsr::artifact::kProfileType.format) {
      profiles[in.choice("preparation", gsr::kPreparations)].push_back(gsr::analysis::read_measured_profile(in));
      continue;
    }
    if (in.format() != gsr::artifact::kStiffnessType.format)
      throw gsr::Error::input("not an input of stiffness-table", {.file = path.string(), .key = "format",
                                                                  .value = in.format(),
                                                                  .expected = "gsr.stiffness or gsr.profile"});
    const gsr::response::StiffnessRecord r = read_record(in, 0);
    const std::string &prep = r.preparation, name = row_name(r);
    const double p = r.measured.pressure;
    if (!r.measured.whole.measured) {  // a layer too thin for the clamps: said, not fatal
      out << "| " << name << " | not measured: " << r.measured.whole.not_measured << " |\n";
      continue;
    }
    const gsr::response::NetworkStiffness& k = r.measured.whole.stiffness;
    ratios[prep].push_back({k.c11 / k.c33, k.c13 / k.c33, k.c55 / k.c33, k.c31 / k.c33});
    for (const bool upper : {false, true}) {
      const std::string which = upper ? "upper half" : "lower half";
      const gsr::response::MeasuredPart& half = upper ? r.measured.upper_half : r.measured.lower_half;
      if (!half.measured) {
        by_depth += "| " + name + " | " + which + " | not measured: " + half.not_measured + " |\n";
        continue;
      }
      const gsr::response::NetworkStiffness& h = half.stiffness;
      halves[prep][which].push_back({h.c33 / p, h.c11 / h.c33, h.c13 / h.c33, h.c55 / h.c33});
      char line[200];
      std::snprintf(line, sizeof line, "| %s | %s | %.1f | %.3f | %.3f | %.3f |\n", name.c_str(), which.c_str(),
                    h.c33 / p, h.c11 / h.c33, h.c13 / h.c33, h.c55 / h.c33);
      by_depth += line;
    }
    char row[400];
    std::snprintf(row, sizeof row, "| %s | %.1f | %.3f | %.3f | %.3f | %.3f | %zu | %zu | %d | %zu | %zu |\n",
                  name.c_str(), k.c33 / p, k.c11 / k.c33, k.c13 / k.c33, k.c31 / k.c33, k.c55 / k.c33,
                  k.free_grains, k.measured_contacts, k.max_iterations, k.max_at_coulomb, k.max_opened);
    out << row;
    if (!k.converged) warn(path.string() + ": a polish did not reach its tolerance");
  }
  if (ratios.empty()) {
    out << "\nNo packing measured.\n";
    return out.str();
  }
  out << "\n| preparation | samples | C11/C33 | C13/C33 | C31/C33 | C55/C33 |\n|---|---|---|---|---|---|\n";
  for (const auto& [prep, rows] : ratios) {
    std::vector<double> c11, c13, c55, c31;
    for (const auto& r : rows) c11.push_back(r[0]), c13.push_back(r[1]), c55.push_back(r[2]), c31.push_back(r[3]);
    out << "| " << prep << " | " << rows.size() << " | " << mean_se(c11) << " | " << mean_se(c13) << " | "
              << mean_se(c31) << " | " << mean_se(c55) << " |\n";
  }
  // Whether the stiffness varies with depth: each half of the layer alone.
  out << "\nEach half of the layer alone (grain centres below or above the middle, the other half fixed):\n\n"
               "| sample | half | C33 / P | C11/C33 | C13/C33 | C55/C33 |\n|---|---|---|---|---|---|\n"
            << by_depth << "\n| preparation | half | samples | C33 / P | C11/C33 | C13/C33 | C55/C33 |\n"
               "|---|---|---|---|---|---|---|\n";
  for (const auto& [prep, by_half] : halves)
    for (const auto& [which, rows] : by_half) {
      std::vector<double> col[4];
      for (const auto& r : rows)
        for (int q = 0; q < 4; ++q) col[q].push_back(r[q]);
      out << "| " << prep << " | " << which << " | " << rows.size() << " | " << mean_se(col[0]) << " | "
                << mean_se(col[1]) << " | " << mean_se(col[2]) << " | " << mean_se(col[3]) << " |\n";
    }
  // The profiles orthotropic elasticity predicts with the measured ratios, nothing fitted.
  bool header = false;
  for (auto& [prep, data] : profiles) {
    if (!ratios.contains(prep)) continue;
    std::vector<double> c11, c13, c55;
    for (const auto& r : ratios[prep]) c11.push_back(r[0]), c13.push_back(r[1]), c55.push_back(r[2]);
    const gsr::analysis::OrthotropicConstants c{mean_error(c11).mean, mean_error(c13).mean,
                                                1.0, mean_error(c55).mean};
    if (!header)
      out << "\nOrthotropic elasticity with the measured ratios (mean over samples), nothing fitted, against "
                   "the measured profiles: chi2 per point (both components, each point weighted by its standard "
                   "error over samples).\n\n| preparation | direction | points | chi2 / point |\n|---|---|---|---|\n";
    header = true;
    std::sort(data.begin(), data.end(), [](const auto& a, const auto& b) { return a.theta_deg < b.theta_deg; });
    gsr::analysis::OrthotropicProfiles theory(data);
    gsr::analysis::ChiSquare all;
    std::vector<double> zz, xz;
    for (std::size_t d = 0; d < data.size(); ++d) {
      theory.evaluate(d, c, zz, xz);
      gsr::analysis::ChiSquare one;
      gsr::analysis::add_residuals(data[d], zz, xz, one);
      all.value += one.value;
      all.points += one.points;
      char row[160];
      std::snprintf(row, sizeof row, "| %s | %s | %zu | %.2f |\n", prep.c_str(), gsr::direction_tag(data[d].theta_deg).c_str(),
                    one.points, one.value / double(one.points));
      out << row;
    }
    char row[160];
    std::snprintf(row, sizeof row, "| %s | all | %zu | %.2f |\n", prep.c_str(), all.points, all.value / double(all.points));
    out << row;
  }
  return out.str();
}

}  // namespace gsr::report

namespace gsr::report {

std::string stiffness_profile_table(const std::vector<std::filesystem::path>& inputs,
                                    const std::function<void(const std::string&)>& warn) {
  std::ostringstream out;
  std::map<std::string, std::vector<std::vector<std::array<double, 5>>>> by_prep;  // prep -> sample -> band
  std::map<std::string, GradedInput> graded;
  int bands = 0;
  for (const auto& path : inputs) {
    const auto in = gsr::formats::open_any(path);
    if (in.format() == gsr::artifact::kProfileType.format) {
      gsr::analysis::ProfileForFit profile = gsr::analysis::read_profile_for_fit(path);
      graded[profile.preparation].profiles.push_back(std::move(profile.sampled));
      continue;
    }
    if (in.format() != gsr::artifact::kStiffnessType.format)
      throw gsr::Error::input("not an input of stiffness-table --bands", {.file = path.string(), .key = "format",
                                                                          .value = in.format(),
                                                                          .expected = "gsr.stiffness or gsr.profile"});
    if (bands == 0) {
      bands = static_cast<int>(in.integer("bands"));
      if (bands == 0)
        throw gsr::Error::input("a stiffness artifact without bands", {.file = path.string(), .key = "attribute 'bands'",
                                                                      .value = "0", .expected = ">= 1"});
    }
    const gsr::response::StiffnessRecord r = read_record(in, bands);
    if (by_prep.empty()) {
      const auto& o = r.measured.options;
      out << "Stiffness in " << bands << " height bands, the whole slab strained through clamps " << o.clamp_over_d
          << " mean diameters thick at the top and the bottom, the bands from " << o.margin_over_d
          << " mean diameters inside them; each band's constants from its own stress against its "
             "own strain (response/network_stiffness.hpp). Band 1 is the lowest; C33 in units of P.\n\n"
             "| sample | band | height / h | C33 / P | C11/C33 | C13/C33 | C31/C33 | C55/C33 | strain zz / imposed | grains |\n"
             "|---|---|---|---|---|---|---|---|---|---|\n";
    }
    const std::string &prep = r.preparation, name = row_name(r);
    const double p = r.measured.pressure;
    const auto& profile = r.measured.profile;
    if (!profile.converged) warn(path.string() + ": a polish did not reach its tolerance");
    const double y_lo = profile.y_bottom, h = profile.y_top - profile.y_bottom;
    std::vector<std::array<double, 5>> rows;
    SampleBands sample{.sample = r.sample};
    for (std::size_t b = 0; b < profile.bands.size(); ++b) {
      const auto& k = profile.bands[b];
      char line[300];
      std::snprintf(line, sizeof line, "| %s | %zu | %.2f-%.2f | %.1f | %.3f | %.3f | %.3f | %.3f | %.2f | %zu |\n",
                    name.c_str(), b + 1, (k.y_lo - y_lo) / h, (k.y_hi - y_lo) / h, k.c33 / p, k.c11 / k.c33,
                    k.c13 / k.c33, k.c31 / k.c33, k.c55 / k.c33, k.zz_strain, k.grains);
      out << line;
      rows.push_back({k.c33 / p, k.c11 / k.c33, k.c13 / k.c33, k.c55 / k.c33, k.zz_strain});
      sample.lo.push_back((k.y_lo - y_lo) / h);
      sample.hi.push_back((k.y_hi - y_lo) / h);
      sample.c.push_back({k.c11 / p, 0.5 * (k.c13 + k.c31) / p, k.c33 / p, k.c55 / p});
    }
    by_prep[prep].push_back(rows);
    graded[prep].samples.push_back(sample);
  }
  if (by_prep.empty())
    throw gsr::Error::input("stiffness-table --bands: no stiffness artifact among the inputs",
                            {.file = inputs.front().string(), .key = "inputs", .value = "profiles only",
                             .expected = "network-stiffness --bands artifacts (and optionally profiles)"});
  out << "\n| preparation | band | samples | C33 / P | C11/C33 | C13/C33 | C55/C33 | strain zz / imposed |\n"
         "|---|---|---|---|---|---|---|---|\n";
  for (const auto& [prep, samples] : by_prep)
    for (int b = 0; b < bands; ++b) {
      std::vector<double> col[5];
      for (const auto& rows : samples)
        for (int q = 0; q < 5; ++q) col[q].push_back(rows[static_cast<std::size_t>(b)][q]);
      out << "| " << prep << " | " << b + 1 << " | " << samples.size() << " | " << mean_se(col[0]) << " | "
          << mean_se(col[1]) << " | " << mean_se(col[2]) << " | " << mean_se(col[3]) << " | " << mean_se(col[4])
          << " |\n";
    }
  out << graded_table(graded);
  return out.str();
}

}  // namespace gsr::report
