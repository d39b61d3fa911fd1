#include "artifact/types.hpp"
#include "report/study_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "artifact/reader.hpp"
#include "core/error.hpp"
#include "core/sha256.hpp"
#include "core/workflow.hpp"
#include "formats/fit_artifact.hpp"
#include "report/angle_table.hpp"
#include "report/packing_table.hpp"
#include "report/paper_values.hpp"

namespace gsr::report {

namespace {

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char s[160];
  std::snprintf(s, sizeof s, f, a, b, c, d);
  return s;
}

struct ProfileSummary {
  double xz_max = 0.0, xz_max_se = 0.0;  // largest |h sigma_xz / F0| and its error bar
  double zz0 = 0.0, zz0_se = 0.0;        // h sigma_zz / F0 at the grid point nearest x = 0
  // x / h of the maximum of sigma_xz (signed), per sample: mean and standard error.
  double xz_peak = 0.0, xz_peak_se = 0.0;
  std::uint64_t used = 0, total = 0;
};

// The agreement column: the measured mean m +- e against the paper's value, "0.820(2)"
// (error in the last digits) or "about 1.1" (no error): the difference in units of the
// combined error, "yes" within 2 of them. "-" where the paper gives no number.
std::string agreement(const std::string& paper, double m, double e) {
  double value = 0.0, error = 0.0;
  bool approximate = false;
  if (paper.rfind("about ", 0) == 0) {
    value = std::strtod(paper.c_str() + 6, nullptr);
    approximate = true;
  } else {
    const auto open = paper.find('('), close = paper.find(')');
    if (open == std::string::npos || close == std::string::npos || close < open) return "-";
    const std::string digits = paper.substr(0, open);
    value = std::strtod(digits.c_str(), nullptr);
    const auto point = digits.find('.');
    const std::size_t decimals = point == std::string::npos ? 0 : digits.size() - point - 1;
    // "0.820(2)": 2e-3, read as text (strtod rounds correctly; no libm pow on a number of the report)
    error = std::strtod((paper.substr(open + 1, close - open - 1) + "e-" + std::to_string(decimals)).c_str(), nullptr);
  }
  const double combined = std::sqrt(error * error + e * e);
  if (!(combined > 0.0) || !std::isfinite(m)) return "-";
  const double z = std::round(10.0 * (m - value) / combined) / 10.0;  // decided as printed
  return fmt(std::fabs(z) <= 2.0 ? "yes (%+.1f)" : "no (%+.1f)", z) + (approximate ? ", the paper gives no error" : "");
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
  std::string checksums;
  for (const auto& path : in.artifacts) {
    const auto a = artifact::ArtifactReader::open_any(path);
    checksums += a.content_sha256() + "  " + std::filesystem::relative(path, in.relative_to).string() + "\n";
    const std::string format = a.format();
    if (format != artifact::kPackingType.format && format != artifact::kProfileType.format && format != artifact::kFitType.format)
      throw Error::input("not an input of the report",
                         {.file = path.string(), .key = "format", .value = "'" + format + "'",
                          .expected = "gsr.packing, gsr.profile or gsr.fit"});
    if (format == artifact::kPackingType.format) packings.push_back(path);
    if (format == artifact::kProfileType.format) {
      ProfileSummary p;
      const auto xz = a.doubles("profile/h_sigma_xz"), se = a.doubles("profile/h_se_xz");
      for (std::size_t k = 0; k < xz.size(); ++k)
        if (std::fabs(xz[k]) > p.xz_max) {
          p.xz_max = std::fabs(xz[k]);
          p.xz_max_se = se[k];
        }
      const auto x = a.doubles("profile/x_over_h"), zz = a.doubles("profile/h_sigma_zz"),
                 zz_se = a.doubles("profile/h_se_zz");
      std::size_t centre = 0;
      for (std::size_t k = 1; k < x.size(); ++k)
        if (std::fabs(x[k]) < std::fabs(x[centre])) centre = k;
      if (centre < zz.size() && centre < zz_se.size()) {
        p.zz0 = zz[centre];
        p.zz0_se = zz_se[centre];
      }
      const PeakPosition at = peak_position_over_samples(x, a.doubles("samples/sigma_xz"), +1.0, a.path().string(),
                                                         "samples/sigma_xz");
      p.xz_peak = at.x;
      p.xz_peak_se = at.x_se;
      p.used = a.unsigned_integer("overloads");
      p.total = a.unsigned_integer("overloads_total");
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

  std::string r = title(in);
  r += "Atman et al. 2005, *Sensitivity of the stress response function to packing preparation*, "
       "reproduced. Numbers are mean +- standard error over samples unless said otherwise; nu is the "
       "plane-strain Poisson ratio of the fit (curvature error, bootstrap error over samples).\n\n";
  r += "## Paper vs measured\n\nThe agreement column: the difference from the paper in units of the combined "
       "error (the paper's and ours), \"yes\" within 2.\n\n"
       "| quantity | preparation | paper | measured | agreement |\n|---|---|---|---|---|\n";
  std::vector<std::string> warnings;
  const auto row = [&](const std::string& quantity, const std::string& prep, const std::string& paper,
                       const std::string& measured, double m, double e) {
    r += "| " + quantity + " | " + prep + " | " + paper + " | " + measured + " | " +
         (paper == "-" ? std::string("-") : agreement(paper, m, e)) + " |\n";
  };
  const auto summaries = summarize_packings(packings);
  for (const auto& [prep, s] : summaries) {
    row("solid fraction (bulk)", prep, paper_values(prep).phi,
        fmt("%.4f +- %.4f (%g samples)", s.phi.mean, s.phi.error, double(s.samples)), s.phi.mean, s.phi.error);
    row("contacts per grain Z", prep, paper_values(prep).z, fmt("%.3f +- %.3f", s.z.mean, s.z.error), s.z.mean,
        s.z.error);
    row("contact anisotropy a2", prep, "-", fmt("%.3f +- %.3f", s.a2.mean, s.a2.error), 0, 0);
    row("contact anisotropy a4", prep, "-", fmt("%.3f +- %.3f", s.a4.mean, s.a4.error), 0, 0);
    if (s.samples < 3)
      warnings.push_back(prep + ": " + std::to_string(s.samples) +
                         " samples; the standard errors over samples are not reliable with fewer than 3");
  }
  for (const auto& [prep, f] : fits) {
    if (const auto& v = f.vertical)
      row("nu, vertical load", prep, paper_values(prep).nu,
          fmt("%.3f +- %.4f +- %.4f, chi2/dof %.2f", v->nu, v->se_curvature, v->se_bootstrap, v->chi2_per_dof), v->nu,
          v->se_bootstrap);
    std::vector<std::string> fitted;  // the directions of this preparation's profiles
    if (profiles.contains(prep))
      for (const auto& [dir, unused] : profiles[prep]) fitted.push_back(dir);
    row("nu, " + degrees_list(fitted) + " deg jointly", prep, "-",
        fmt("%.3f +- %.4f +- %.4f, chi2/dof %.2f", f.joint.nu, f.joint.se_curvature, f.joint.se_bootstrap,
            f.joint.chi2_per_dof),
        0, 0);
    const auto check_fit = [&](const std::string& which, const analysis::IsotropicFitRecord& fit) {
      const double chi = fit.chi2_per_dof;
      if (std::isnan(fit.se_bootstrap))
        warnings.push_back(prep + ", nu " + which + ": no bootstrap error (nan): the directions' profiles rest on "
                           "different samples (a sample without a linear overload in one direction)");
      if (fit.at_bound)
        warnings.push_back(prep + ", nu " + which + ": the fit sits on a bound of elastic_fit.nu_min .. nu_max; "
                           "the best nu may lie outside the range");
      if (chi > 3.0)
        warnings.push_back(prep + ", nu " + which + ": chi2/dof = " + fmt("%.3g", chi) +
                           ": isotropic elasticity misses the profiles by more than their error bars");
    };
    if (f.vertical) check_fit("vertical", *f.vertical);
    check_fit("joint", f.joint);
    const analysis::OrthotropicFitRecord& o = f.orthotropic;
    row("orthotropic C11 / C33, all directions", prep, "-", fmt("%.3f +- %.3f", o.c11, o.c11_se), 0, 0);
    row("orthotropic C13 / C33, all directions", prep, "-", fmt("%.3f +- %.3f", o.c13, o.c13_se), 0, 0);
    row("orthotropic C55 / C33, all directions", prep, "-",
        fmt("%.3f +- %.3f, chi2/dof %.2f", o.c55, o.c55_se, o.chi2_per_dof), 0, 0);
    if (!o.converged)
      warnings.push_back(prep + ", orthotropic fit: the simplex did not converge within its budget");
  }
  for (const auto& [prep, dirs] : profiles)
    for (const auto& [dir, p] : dirs) {
      row("h sigma_zz(0) / F0, " + dir, prep, "-", fmt("%.3f +- %.3f", p.zz0, p.zz0_se), 0, 0);
      row("max abs(h sigma_xz / F0), " + dir, prep, "-",
          fmt("%.3f +- %.3f (%g of %g overloads linear)", p.xz_max, p.xz_max_se, double(p.used), double(p.total)), 0,
          0);
      row("x / h of the sigma_xz maximum, " + dir, prep, "-",
          std::isnan(p.xz_peak_se) && !std::isnan(p.xz_peak)
              ? fmt("%.2f (one sample's maximum)", p.xz_peak)
              : fmt("%.2f +- %.2f (per-sample maxima)", p.xz_peak, p.xz_peak_se),
          0, 0);
      if (p.total > 0 && 2 * p.used < p.total)
        warnings.push_back(prep + ", " + dir + ": only " + std::to_string(p.used) + " of " + std::to_string(p.total) +
                           " overloads stayed linear; the profile rests on a minority of the load points");
    }
  // The shear-maximum ratio at the paper's directions, for the section on its claim.
  std::vector<std::pair<std::string, std::pair<double, double>>> shear_ratios;
  if (profiles.contains("rain-like") && profiles.contains("grain-by-grain"))
    for (const auto& [dir, rl] : profiles["rain-like"]) {
      if (!profiles["grain-by-grain"].contains(dir)) continue;
      const ProfileSummary& gg = profiles["grain-by-grain"][dir];
      // The ratio of two means and its error from their relative errors, as sqrt of a sum of
      // squares, not std::hypot: libm's hypot need not give the same bits everywhere, and
      // these numbers reach report.md.
      const auto ratio_row = [&](const std::string& quantity, double g, double g_se, double r_, double r_se,
                                 const std::string& paper) {
        const double ratio = g / r_;
        const double a = g_se / g, b = r_se / r_;
        const double err = std::fabs(ratio) * std::sqrt(a * a + b * b);
        row(quantity + dir, "both", paper, fmt("%.3f +- %.3f", ratio, err), ratio, err);
        return std::pair{ratio, err};
      };
      // The paper's statements are about its two directions only.
      const bool papers = dir == "0 deg" || dir == "45 deg";
      const auto shear = ratio_row("sigma_xz maxima GG / RL, ", gg.xz_max, gg.xz_max_se, rl.xz_max, rl.xz_max_se,
                                   papers ? kPaperShearMaximumRatio : "-");
      if (papers) shear_ratios.push_back({dir, shear});
      ratio_row("h sigma_zz(0) GG / RL, ", gg.zz0, gg.zz0_se, rl.zz0, rl.zz0_se,
                papers ? kPaperNormalStressComparison : "-");
    }
  if (!shear_ratios.empty()) {
    // The paper's claim, stated plainly: each ratio against 1 (no difference) and against
    // 1.1, in its standard errors, decided on the printed (rounded) values.
    r += "\n## The paper's GG / RL claim\n\n\"The amplitude of the shear maximum is typically 10 % larger in the "
         "more anisotropic case (GG)\" (Atman et al. 2005). The ratio of the sigma_xz maxima, its error from the "
         "standard errors over samples of both maxima:\n\n";
    int reproduced = 0, judged = 0;
    for (const auto& [dir, v] : shear_ratios) {
      const auto [ratio, err] = v;
      if (!(err > 0.0) || !std::isfinite(err)) {
        r += "- " + dir + ": " + fmt("%.3f", ratio) + ", without an error bar (fewer than two samples): no verdict.\n";
        continue;
      }
      const double from_one = std::round(10.0 * (ratio - 1.0) / err) / 10.0;
      const double from_paper = std::round(10.0 * (ratio - 1.1) / err) / 10.0;
      const bool holds = std::fabs(from_paper) <= 2.0;
      reproduced += holds ? 1 : 0;
      ++judged;
      r += "- " + dir + ": " + fmt("%.3f +- %.3f", ratio, err) + ", " + fmt("%+.1f", from_one) +
           " errors from 1 and " + fmt("%+.1f", from_paper) + " from 1.1: " +
           (holds ? "consistent with the paper's 10 %" : "the paper's 10 % is excluded at more than 2 errors") +
           (std::fabs(from_one) > 2.0 ? "; GG and RL differ by more than 2 errors" : "; no GG / RL difference beyond 2 errors") +
           ".\n";
    }
    if (judged > 0)
      r += "\nSo the paper's 10 % " +
         std::string(reproduced == judged ? "holds at every load direction of the paper measured here."
                     : reproduced == 0 ? "is not reproduced at any load direction of the paper measured here."
                                       : "holds at some of the paper's load directions only.") +
         "\n";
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

}  // namespace gsr::report
