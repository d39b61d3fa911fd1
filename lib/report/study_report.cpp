#include "formats/profile_artifact.hpp"
#include "formats/schemas.hpp"
#include "artifact/types.hpp"
#include "report/study_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "analysis/profile_peaks.hpp"
#include "analysis/verdict.hpp"
#include "artifact/reader.hpp"
#include "core/error.hpp"
#include "core/sha256.hpp"
#include "core/workflow.hpp"
#include "formats/fit_artifact.hpp"
#include "report/angle_table.hpp"
#include "report/packing_table.hpp"
#include "report/gg_rl_claim.hpp"
#include "report/paper_values.hpp"

namespace gsr::report {

namespace {

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char s[160];
  std::snprintf(s, sizeof s, f, a, b, c, d);
  return s;
}

// A profile's overload counts and the samples it rests on (its peaks come with the fit:
// formats/fit_artifact.hpp).
struct ProfileSummary {
  std::uint64_t used = 0, total = 0;
  std::vector<std::int64_t> samples;  // the samples with at least one linear overload
};

// A paper value "0.820(2)" (error in the last digits) as value and error; false for text
// without a number and error ("about 1.1", "-", a qualitative statement).
bool paper_number(const std::string& paper, double& value, double& error) {
  const auto open = paper.find('('), close = paper.find(')');
  if (open == std::string::npos || close == std::string::npos || close < open) return false;
  const std::string digits = paper.substr(0, open);
  value = std::strtod(digits.c_str(), nullptr);
  const auto point = digits.find('.');
  const std::size_t decimals = point == std::string::npos ? 0 : digits.size() - point - 1;
  // "0.820(2)": 2e-3, read as text (strtod rounds correctly; no libm pow on a number of the report)
  error = std::strtod((paper.substr(open + 1, close - open - 1) + "e-" + std::to_string(decimals)).c_str(), nullptr);
  return true;
}

// The verdict column: the measured m +- e against the paper's value for this preparation
// (the claim) and for the other one (the alternative it must be told apart from).
std::string verdict_of(const std::string& paper, const std::string& other, double m, double e) {
  double value = 0.0, error = 0.0, alt = 0.0, alt_error = 0.0;
  if (!paper_number(paper, value, error)) return "-";
  if (!paper_number(other, alt, alt_error)) return "-";
  const analysis::Comparison c = analysis::compare({.value = m, .error = e}, value, error, alt, alt_error);
  return analysis::comparison_text(c, "the paper", "the other preparation's " + other);
}

// The load directions are keyed "45 deg", "-30 deg" (the report's row labels).
std::string tag_degrees(const std::string& key) { return key.substr(0, key.find(' ')); }

// Direction keys in the order of their angles (-30 before 0 before 45).
struct ByAngle {
  bool operator()(const std::string& a, const std::string& b) const {
    return std::strtod(a.c_str(), nullptr) < std::strtod(b.c_str(), nullptr);
  }
};

// "0 and 45", "0, 30 and 60": the directions of `keys` in words.
std::string degrees_list(const std::vector<std::string>& keys) {
  std::string text;
  for (std::size_t k = 0; k < keys.size(); ++k)
    text += (k == 0 ? "" : k + 1 == keys.size() ? " and " : ", ") + tag_degrees(keys[k]);
  return text;
}

// The title names what the reader ran: the workflow, or the run folder when its name or
// its file is not the workflow's own (a WORKFLOW_FILE given to make, a renamed copy).
std::string title(const StudyInputs& in) {
  const std::string run = in.run.empty() ? in.workflow : in.run;
  const std::string own_file = "workflows/" + run + ".yaml";
  const bool own = run == in.workflow &&
                   (in.workflow_file.empty() || in.workflow_file == own_file ||
                    (in.workflow_file.size() > own_file.size() &&
                     in.workflow_file.ends_with("/" + own_file)));
  std::string t = own ? "# Report: workflow `" + run + "`\n\n" : "# Report: run `" + run + "`\n\n";
  if (!in.workflow_file.empty())
    t += "Workflow file `" + in.workflow_file + "`" +
         (own ? "" : " (its name key: `" + in.workflow + "`)") + ", run folder `" + run + "`.\n\n";
  return t;
}

}  // namespace

std::string study_report(const StudyInputs& in) {
  std::vector<std::filesystem::path> packings;
  std::map<std::string, std::map<std::string, ProfileSummary, ByAngle>> profiles;  // prep -> dir -> summary
  std::map<std::string, analysis::FitArtifact> fits;
  std::map<std::string, std::filesystem::path> fit_paths;
  std::string checksums;
  for (const auto& path : in.artifacts) {
    const auto a = gsr::formats::open_any(path);
    checksums += a.content_sha256() + "  " + std::filesystem::relative(path, in.relative_to).string() + "\n";
    const std::string format = a.format();
    if (format != artifact::kPackingType.format && format != artifact::kProfileType.format && format != artifact::kFitType.format)
      throw Error::input("not an input of the report",
                         {.file = path.string(), .key = "format", .value = "'" + format + "'",
                          .expected = "gsr.packing, gsr.profile or gsr.fit"});
    if (format == artifact::kPackingType.format) packings.push_back(path);
    if (format == artifact::kProfileType.format) {
      ProfileSummary p;
      p.used = a.unsigned_integer("overloads");
      p.total = a.unsigned_integer("overloads_total");
      p.samples = analysis::read_sample_numbers(a);
      const double dir = a.number("direction_deg");
      auto& of_prep = profiles[a.choice("preparation", gsr::kPreparations)];
      if (of_prep.contains(fmt("%g deg", dir)))
        throw Error::input("a second profile of the same preparation and direction",
                           {.file = path.string(), .key = "direction_deg", .value = fmt("%g", dir),
                            .expected = "one profile per preparation and direction"});
      of_prep[fmt("%g deg", dir)] = p;
    }
    if (format == artifact::kFitType.format) {
      const analysis::FitArtifact fit = analysis::read_fit(a);
      const std::string prep = fit.preparation;
      fit_paths[prep] = path;
      if (fits.contains(prep))
        throw Error::input("a second fit of the same preparation",
                           {.file = path.string(), .key = "preparation", .value = prep, .expected = "one fit.h5 each"});
      fits[prep] = fit;
    }
  }
  // Every preparation with profiles has its fit and the other way round: a missing one
  // would leave rows out of the tables without a word.
  for (const auto& [prep, unused] : profiles)
    if (!fits.contains(prep))
      throw Error::input("profiles without a fit", {.key = "--in", .value = prep, .expected = "its fit.h5 among the inputs"});
  for (const auto& [prep, unused] : fits)
    if (!profiles.contains(prep))
      throw Error::input("a fit without profiles", {.key = "--in", .value = prep, .expected = "its profile-<dir>.h5 among the inputs"});

  // Each preparation's peaks by both estimators, for the directions of its own profiles.
  std::map<std::string, PeaksByDirection> peaks;
  for (const auto& [prep, dirs] : profiles) {
    const auto a = gsr::formats::open(fit_paths[prep], artifact::kFitType);
    const std::vector<std::string> names = a.dataset_names();
    for (const auto& [dir, unused] : dirs)
      for (const std::string estimator : {"raw", "orthotropic"}) {
        const std::string tag = direction_tag(std::strtod(dir.c_str(), nullptr));
        // A direction the fit did not use (a sweep profile beside the load directions' fit)
        // has no peaks there: its rows are left out.
        if (std::find(names.begin(), names.end(), analysis::peaks_group(estimator, tag) + "value") == names.end()) continue;
        peaks[prep][estimator][dir] = analysis::read_peaks(a, estimator, tag);
      }
  }

  std::string r = title(in);
  r += "Atman et al. 2005, *Sensitivity of the stress response function to packing preparation*, "
       "reproduced. Every error is a standard error over samples (the packing is the independent unit), "
       "calibrated as docs/error-calibration.md describes: for a mean, s / sqrt(n) times sqrt((n - 1) / (n - 3)); "
       "for a fitted or derived number, the spread of its bootstrap over samples (each draw refitted with its own "
       "error bars), with the bootstrap's bias beside it; for a maximum of a mean profile (rows \"..., mean profile\": "
       "the vertex of the least-squares parabola within " + fmt("%g", analysis::kRawPeakReach) +
       " h of the highest point), that spread times sqrt(n / (n - 3)). nu is the plane-strain Poisson ratio of the fit.\n\n";
  r += "## Paper vs measured\n\nThe verdict column: the measured value against the paper's for this preparation "
       "and against the paper's for the other preparation (the difference the paper reports), each within 2 "
       "combined errors or not: agrees (this one, not the other), undecided (both), disagrees (not this one). A "
       "fit whose chi2/dof exceeds what the right model gives (" +
       fmt("%.2f", analysis::kChi2PerDofRejected) +
       ", docs/error-calibration.md) rejects its model: its constant is not a measurement and is not judged.\n\n"
       "| quantity | preparation | paper | measured | verdict |\n|---|---|---|---|---|\n";
  std::vector<std::string> warnings;
  const auto other_of = [](const std::string& prep) {
    return prep == "rain-like" ? std::string("grain-by-grain") : std::string("rain-like");
  };
  const auto row = [&](const std::string& quantity, const std::string& prep, const std::string& paper,
                       const std::string& measured, const std::string& verdict) {
    r += "| " + quantity + " | " + prep + " | " + paper + " | " + measured + " | " + (paper == "-" ? std::string("-") : verdict) +
         " |\n";
  };
  const auto judged = [&](const std::string& quantity, const std::string& prep, const std::string& paper,
                          const std::string& other, const std::string& measured, double m, double e) {
    const std::string v = verdict_of(paper, other, m, e);
    if (v.rfind("disagrees", 0) == 0)
      warnings.push_back(prep + ", " + quantity + ": " + measured + " disagrees with the paper's " + paper + " (" +
                         v.substr(v.find('(') + 1, v.find(" errors") - v.find('(') - 1) + " errors)");
    row(quantity, prep, paper, measured, v);
  };
  // "0.8196 +- 0.0003", or the mean alone where no error is calibrated (fewer than 4 samples).
  const auto mean_text = [](const MeanError& m, const char* spec) {
    return std::isfinite(m.error) ? fmt(spec, m.mean, m.error)
                                  : fmt(std::string(spec).substr(0, std::string(spec).find(' ')).c_str(), m.mean) +
                                        " (no error: fewer than 4 samples)";
  };
  const auto summaries = summarize_packings(packings);
  for (const auto& [prep, s] : summaries) {
    const PaperPreparationValues mine = paper_values(prep), theirs = paper_values(other_of(prep));
    judged("solid fraction (bulk)", prep, mine.phi, theirs.phi,
           mean_text(s.phi, "%.4f +- %.4f") + fmt(" (%g samples)", double(s.samples)), s.phi.mean, s.phi.error);
    judged("contacts per grain Z", prep, mine.z, theirs.z, mean_text(s.z, "%.3f +- %.3f"), s.z.mean, s.z.error);
    row("contact anisotropy a2", prep, "-", mean_text(s.a2, "%.3f +- %.3f"), "-");
    row("contact anisotropy a4", prep, "-", mean_text(s.a4, "%.3f +- %.3f"), "-");
    if (s.samples < 4)
      warnings.push_back(prep + ": " + std::to_string(s.samples) +
                         " samples; a calibrated error needs at least 4 (docs/error-calibration.md)");
  }
  // An isotropic fit's nu: a measurement only where the model is not rejected.
  const auto nu_text = [](const analysis::IsotropicFitRecord& f) {
    if (analysis::model_rejected(f.chi2_per_dof, analysis::kChi2PerDofRejected))
      return fmt("%.3f, model rejected (chi2/dof %.2f): no error stated", f.nu, f.chi2_per_dof);
    return fmt("%.3f +- %.3f (bias %+.3f), chi2/dof %.2f", f.nu, f.se_bootstrap, f.bias_bootstrap, f.chi2_per_dof);
  };
  for (const auto& [prep, f] : fits) {
    if (const auto& v = f.vertical) {
      if (analysis::model_rejected(v->chi2_per_dof, analysis::kChi2PerDofRejected))
        row("nu, vertical load", prep, paper_values(prep).nu, nu_text(*v), "not judged: model rejected");
      else
        judged("nu, vertical load", prep, paper_values(prep).nu, paper_values(other_of(prep)).nu, nu_text(*v), v->nu,
               v->se_bootstrap);
    }
    std::vector<std::string> fitted;  // the directions of this preparation's profiles
    if (profiles.contains(prep))
      for (const auto& [dir, unused] : profiles[prep]) fitted.push_back(dir);
    row("nu, " + degrees_list(fitted) + " deg jointly", prep, "-", nu_text(f.joint), "-");
    const auto check_fit = [&, prep = prep](const std::string& which, const analysis::IsotropicFitRecord& fit) {
      if (std::isnan(fit.se_bootstrap))
        warnings.push_back(prep + ", nu " + which + ": no bootstrap error (nan): fewer than 4 samples, or the "
                           "directions' profiles rest on different samples (a sample without a linear overload in one "
                           "direction)");
      if (fit.at_bound)
        warnings.push_back(prep + ", nu " + which + ": the fit sits on a bound of elastic_fit.nu_min .. nu_max; "
                           "the best nu may lie outside the range");
      if (analysis::model_rejected(fit.chi2_per_dof, analysis::kChi2PerDofRejected))
        warnings.push_back(prep + ", nu " + which + ": chi2/dof = " + fmt("%.3g", fit.chi2_per_dof) +
                           " rejects isotropic elasticity (the right model gives at most " +
                           fmt("%.2f", analysis::kChi2PerDofRejected) + ")");
    };
    if (f.vertical) check_fit("vertical", *f.vertical);
    check_fit("joint", f.joint);
    const analysis::OrthotropicFitRecord& o = f.orthotropic;
    const bool rejected = analysis::model_rejected(o.chi2_per_dof, analysis::kChi2PerDofRejected);
    const auto c_text = [&](double v, double e, double bias) {
      return rejected ? fmt("%.3f (model rejected)", v) : fmt("%.3f +- %.3f (bias %+.3f)", v, e, bias);
    };
    row("orthotropic C11 / C33, all directions", prep, "-", c_text(o.c11, o.c11_se, o.c11_bias), "-");
    row("orthotropic C13 / C33, all directions", prep, "-", c_text(o.c13, o.c13_se, o.c13_bias), "-");
    row("orthotropic C55 / C33, all directions", prep, "-",
        c_text(o.c55, o.c55_se, o.c55_bias) + fmt(", chi2/dof %.2f", o.chi2_per_dof), "-");
    if (rejected)
      warnings.push_back(prep + ", orthotropic fit: chi2/dof = " + fmt("%.3g", o.chi2_per_dof) +
                         " rejects orthotropic elasticity (the right model gives at most " +
                         fmt("%.2f", analysis::kChi2PerDofRejected) + ")");
    if (!o.converged)
      warnings.push_back(prep + ", orthotropic fit: the simplex did not converge within its budget");
  }
  const auto peak_text = [](const analysis::Estimate& e, const char* spec) {
    return std::isfinite(e.error) ? fmt(spec, e.value, e.error) + fmt(" (bias %+.3f)", e.bias)
                                  : fmt("%.3f (no error: fewer than 4 samples)", e.value);
  };
  for (const auto& [prep, dirs] : profiles)
    for (const auto& [dir, p] : dirs) {
      for (const std::string estimator : {"raw", "orthotropic"}) {
        if (!peaks[prep][estimator].contains(dir)) continue;
        const analysis::PeakEstimates& pk = peaks[prep][estimator][dir];
        const std::string by = estimator == "raw" ? "mean profile" : "orthotropic curve";
        row("max abs(h sigma_xz / F0), " + dir + ", " + by, prep, "-",
            peak_text(pk.numbers[0], "%.3f +- %.3f") +
                (estimator == "raw" ? fmt(" (%g of %g overloads linear)", double(p.used), double(p.total)) : ""),
            "-");
        row("x / h of the sigma_xz maximum, " + dir + ", " + by, prep, "-", peak_text(pk.numbers[1], "%.3f +- %.3f"),
            "-");
        row("max h sigma_zz / F0, " + dir + ", " + by, prep, "-", peak_text(pk.numbers[2], "%.3f +- %.3f"), "-");
      }
      if (summaries.contains(prep) && p.samples.size() < summaries.at(prep).samples) {
        std::string missing;  // the packings' sample numbers are 1 .. n
        for (std::int64_t k = 1; k <= static_cast<std::int64_t>(summaries.at(prep).samples); ++k)
          if (std::find(p.samples.begin(), p.samples.end(), k) == p.samples.end())
            missing += (missing.empty() ? "s" : ", s") + fmt(k < 10 ? "0%g" : "%g", double(k));
        warnings.push_back(prep + ", " + dir + ": the profile rests on " + std::to_string(p.samples.size()) + " of " +
                           std::to_string(summaries.at(prep).samples) + " samples; " +
                           (missing.empty() ? std::string("some samples are not among the packings given")
                                            : missing + " had no linear overload in this direction"));
      }
      if (p.total > 0 && p.used < p.total)
        warnings.push_back(prep + ", " + dir + ": " + std::to_string(p.total - p.used) + " of " +
                           std::to_string(p.total) + " overloads left out as nonlinear (overload.linearity_tolerance)" +
                           (2 * p.used <= p.total ? "; the profile rests on at most half of the load points" : ""));
    }
  if (peaks.contains("rain-like") && peaks.contains("grain-by-grain")) {
    std::vector<std::string> paper_dirs;  // the paper's statements are about its two directions only
    for (const std::string d : {"0 deg", "45 deg"})
      if (profiles["rain-like"].contains(d) && profiles["grain-by-grain"].contains(d)) paper_dirs.push_back(d);
    r += gg_rl_claim_section(peaks["grain-by-grain"], peaks["rain-like"], paper_dirs);
  }
  if (!fits.empty()) {
    // Does anisotropy explain a poor isotropic fit? The same data, one model with one
    // parameter and one with three, beside the fabric of the same packings.
    r += "\n## Isotropic against orthotropic elasticity\n\nBoth fitted to the profiles of every load direction "
         "jointly (chi2 over both components; degrees of freedom: points minus 1 and minus 3). The orthotropic "
         "medium has a vertical axis, C11 (xx), C13, C33 (zz), C55 (shear); C11 = C33 and C55 = (C11 - C13) / 2 "
         "is isotropic. a2, a4: the contact-angle anisotropy of the same packings.\n\n"
         "| preparation | chi2/dof isotropic | chi2/dof orthotropic | C11 / C33 | C13 / C33 | C55 / C33 | "
         "(C11 - C13) / 2 C55 | a2 | a4 |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& [prep, f] : fits) {
      const auto s = summaries.find(prep);
      const std::string fabric = s == summaries.end() ? "- | -"
                                                      : fmt("%.3f +- %.3f | %.3f +- %.3f", s->second.a2.mean,
                                                            s->second.a2.error, s->second.a4.mean, s->second.a4.error);
      const analysis::OrthotropicFitRecord& o = f.orthotropic;
      r += "| " + prep + " | " + fmt("%.2f", f.joint.chi2_per_dof) + " | " + fmt("%.2f", o.chi2_per_dof) + " | " +
           fmt("%.3f +- %.3f", o.c11, o.c11_se) + " | " + fmt("%.3f +- %.3f", o.c13, o.c13_se) + " | " +
           fmt("%.3f +- %.3f", o.c55, o.c55_se) + " | " + fmt("%.3f", (o.c11 - o.c13) / (2.0 * o.c55)) + " | " +
           fabric + " |\n";
    }
  }
  std::vector<std::string> all_dirs;  // every direction with a profile
  for (const auto& [prep, dirs] : profiles)
    for (const auto& [dir, unused] : dirs)
      if (std::find(all_dirs.begin(), all_dirs.end(), dir) == all_dirs.end()) all_dirs.push_back(dir);
  std::sort(all_dirs.begin(), all_dirs.end(), ByAngle{});
  r += "\n## Warnings\n\n";
  if (warnings.empty()) r += "None: every fit lies inside its range with chi2/dof at most 3, every error bar rests on "
                             "at least 3 samples, and most overloads stayed linear.\n";
  for (const auto& w : warnings) r += "- " + w + "\n";
  // Figures 10 and 11 are those of one preparation each: the ones this study has.
  std::string fit_figures;
  for (const auto& [prep, figure] : {std::pair{"rain-like", "10"}, {"grain-by-grain", "11"}})
    if (summaries.contains(prep))
      fit_figures += std::string("Figure ") + figure + ": the " + prep +
                     " profiles with isotropic elasticity at the fitted nu.\n\n![figure " + figure + "](figure" + figure +
                     ".png)\n\n";
  r += "\n## Figures\n\n"
       "Figure 6: contact-normal (black) and contact-force (grey) angle distributions, RL and GG.\n\n"
       "![figure 6](figure6.png)\n\n"
       "Figure 7: change of the contact forces in response to one overload (black: increase, red: decrease; "
       "width by size).\n\n![figure 7](figure7.png)\n\n"
       "Figures 8 and 9: h sigma_zz / F0 and h sigma_xz / F0 against x / h, RL and GG, " +
       (all_dirs == std::vector<std::string>{"0 deg", "45 deg"} ? std::string("vertical and 45-degree loads")
                                                            : "loads at " + degrees_list(all_dirs) + " degrees") +
       ".\n\n![figure 8](figure8.png)\n\n![figure 9](figure9.png)\n\n" +
       fit_figures +
       "Tables: `packings.md` (microstructure), `profiles.md`, `fits.md`, `responses.txt` (audit of the "
       "figure-7 sample); SVG versions of every figure beside the PNGs.\n";
  r += "\n## Parameter files\n\n";
  for (const auto& p : in.parameter_files)
    r += "- `" + std::filesystem::relative(p, in.relative_to).string() + "` sha256 " + sha256_file_hex(p) + "\n";
  r += "\n## Inputs (content_sha256 of each artifact)\n\n```\n" + checksums + "```\n";
  return r;
}

std::string headline_of_fits(const std::vector<std::filesystem::path>& fits) {
  std::map<std::string, PeaksByDirection> peaks;
  for (const auto& path : fits) {
    const auto a = gsr::formats::open(path, artifact::kFitType);
    const std::string prep = a.choice("preparation", gsr::kPreparations);
    for (const auto& [tag, key] : {std::pair{"0deg", "0 deg"}, {"45deg", "45 deg"}})
      if (a.attributes().contains(std::string("errors_") + tag))
        for (const std::string estimator : {"raw", "orthotropic"}) peaks[prep][estimator][key] = analysis::read_peaks(a, estimator, tag);
  }
  if (!peaks.contains("rain-like") || !peaks.contains("grain-by-grain"))
    throw Error::input("the headline needs the fits of both preparations",
                       {.key = "--in", .expected = "rain-like/fit.h5 and grain-by-grain/fit.h5"});
  const std::string line =
      headline_line(shear_claim_verdicts(peaks["grain-by-grain"], peaks["rain-like"], {"0 deg", "45 deg"}));
  if (line.empty()) throw Error::input("no direction of the paper (0 or 45 degrees) in both fits", {.key = "--in"});
  return line;
}

}  // namespace gsr::report
