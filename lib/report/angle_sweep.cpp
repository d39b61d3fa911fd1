#include "report/angle_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "analysis/verdict.hpp"
#include "artifact/types.hpp"
#include "core/det_math.hpp"
#include "core/error.hpp"
#include "core/params.hpp"
#include "core/workflow.hpp"
#include "formats/fit_artifact.hpp"
#include "formats/profile_artifact.hpp"
#include "formats/response_artifact.hpp"
#include "report/angle_table.hpp"

namespace gsr::report {

namespace {

struct Direction {
  ProfilePeaks measured, isotropic, orthotropic;
  std::uint64_t overloads = 0, total = 0;
};

struct Fit {
  analysis::FitArtifact numbers;
  std::size_t directions = 0;  // with curves of both fits
};

std::string fmt(const char* f, double a, double b = 0.0) {
  char s[96];
  std::snprintf(s, sizeof s, f, a, b);
  return s;
}
std::string value_se(double v, double se) { return std::isnan(se) ? fmt("%.3f", v) : fmt("%.3f +- %.3f", v, se); }
std::string position_se(double v, double se) { return std::isnan(se) ? fmt("%.2f", v) : fmt("%.2f +- %.2f", v, se); }

// The theory curves of a fit for one direction: zz and xz, or empty when absent.
ProfilePeaks theory(const artifact::ArtifactReader& fit, const std::string& model, const std::string& dir,
                    std::vector<double>& x, std::vector<double>& zz, std::vector<double>& xz) {
  const auto curve = analysis::read_fit_curve(fit, model, dir);
  if (!curve) {
    x.clear(), zz.clear(), xz.clear();
    return curve_peaks({}, {}, {});
  }
  x = curve->x_over_h, zz = curve->h_sigma_zz, xz = curve->h_sigma_xz;
  return curve_peaks(x, zz, xz);
}

}  // namespace

AngleSweepOutput angle_sweep(const std::vector<artifact::ArtifactReader>& readers) {
  std::map<std::string, std::map<double, Direction>> sweep;  // prep -> theta -> peaks
  std::map<std::string, Fit> fits;
  std::map<std::string, std::map<std::int64_t, std::map<double, response::ResponseData>>> responses;  // prep -> sample -> theta
  std::vector<const artifact::ArtifactReader*> fit_files;
  AngleSweepOutput out;
  std::map<std::string, std::string>& tables = out.tables;
  std::ostringstream md;

  for (const auto& in : readers) {
    const std::string format = in.format();
    const std::string prep = in.choice("preparation", kPreparations);
    if (format == artifact::kProfileType.format) {
      const auto scaled = analysis::read_scaled_profile(in);
      const auto& x = scaled.x_over_h;
      const auto &zz = scaled.h_sigma_zz, &zz_se = scaled.h_se_zz, &xz = scaled.h_sigma_xz, &xz_se = scaled.h_se_xz;
      const auto rows = analysis::read_sample_rows(in);
      const double theta = in.number("direction_deg");
      Direction& d = sweep[prep][theta];
      d.measured = measured_peaks(x, zz, zz_se, xz, xz_se, rows.sigma_zz, rows.sigma_xz);
      d.overloads = in.unsigned_integer("overloads");
      d.total = in.unsigned_integer("overloads_total");
      std::string table = "# " + prep + ", load " + direction_tag(theta) + ": x/h  h*sigma_zz/F0  se  h*sigma_xz/F0  se\n";
      char line[160];
      for (std::size_t k = 0; k < x.size(); ++k) {
        std::snprintf(line, sizeof line, "%.6g %.6g %.6g %.6g %.6g\n", x[k], zz[k], zz_se[k], xz[k], xz_se[k]);
        table += line;
      }
      tables[prep + "-" + direction_tag(theta) + ".dat"] = table;
    } else if (format == artifact::kFitType.format) {
      if (fits.contains(prep))
        throw Error::input("two fits of one preparation", {.file = in.path().string(), .key = "preparation",
                                                           .value = prep, .expected = "one fit-sweep.h5 each"});
      fit_files.push_back(&in);
      fits[prep].numbers = analysis::read_fit(in);
    } else if (format == response::kResponseType.format) {
      response::ResponseData r = response::read_response(in);
      const double theta = r.direction_deg;
      responses[prep][in.integer("sample")][theta] = std::move(r);
    } else {
      throw Error::input("not an input of angle-table", {.file = in.path().string(), .key = "format",
                                                         .value = format,
                                                         .expected = "gsr.profile, gsr.fit or gsr.response"});
    }
  }

  // The fits' curves and peaks, per direction of the profiles.
  for (const auto* fit : fit_files) {
    const std::string prep = fit->choice("preparation", kPreparations);
    for (auto& [theta, d] : sweep[prep]) {
      const std::string dir = direction_tag(theta);
      std::vector<double> x, izz, ixz, ox, ozz, oxz;
      d.isotropic = theory(*fit, "joint", dir, x, izz, ixz);
      d.orthotropic = theory(*fit, "orthotropic", dir, ox, ozz, oxz);
      if (x.empty()) continue;
      ++fits[prep].directions;
      std::string table = "# " + prep + ", load " + dir + ": x/h  isotropic h*sigma_zz/F0, h*sigma_xz/F0  orthotropic zz, xz\n";
      char line[200];
      for (std::size_t k = 0; k < x.size(); ++k) {
        std::snprintf(line, sizeof line, "%.6g %.6g %.6g %.6g %.6g\n", x[k], izz[k], ixz[k],
                      ozz.empty() ? NAN : ozz[k], oxz.empty() ? NAN : oxz[k]);
        table += line;
      }
      tables[prep + "-fit-" + dir + ".dat"] = table;
    }
  }

  md << "# Load-angle sweep\n\nThe response to one localized force F0 at theta degrees from the vertical "
               "(positive: with a +x component), from the packings of the workflow's study. Heights: h sigma / F0 of "
               "the mean profile, +- its standard error there; positions: x / h, mean +- standard error of each "
               "sample's own extremum. iso, ortho: isotropic and orthotropic elasticity fitted to every direction "
               "of the sweep at once (fit-sweep.h5).\n";
  for (auto& [prep, by_theta] : sweep) {
    std::string peaks = "# " + prep + ": theta  measured [value se x x_se] for zz_max, xz_max, xz_min;"
                        "  isotropic [value x] for the same three;  orthotropic [value x] for the same three\n";
    const auto m = [](const Peak& p) { return fmt("%.6g %.6g ", p.value, p.value_se) + fmt("%.6g %.6g ", p.x, p.x_se); };
    const auto t = [](const Peak& p) { return fmt("%.6g %.6g ", p.value, p.x); };
    for (const auto& [theta, d] : by_theta) {
      peaks += params::format_number(theta) + " " + m(d.measured.zz_max) + m(d.measured.xz_max) +
               m(d.measured.xz_min) + t(d.isotropic.zz_max) + t(d.isotropic.xz_max) + t(d.isotropic.xz_min) +
               t(d.orthotropic.zz_max) + t(d.orthotropic.xz_max) + t(d.orthotropic.xz_min);
      peaks.back() = '\n';
    }
    tables[prep + "-peaks.dat"] = peaks;

    md << "\n## " << prep << "\n\n";
    if (fits.contains(prep)) {
      const Fit& f = fits[prep];
      const auto& iso = f.numbers.joint;
      const auto& o = f.numbers.orthotropic;
      // A fit whose chi2/dof rejects its model has constants without an error (docs/error-calibration.md).
      const auto constant = [](double v, double se, double chi2_per_dof) {
        return analysis::model_rejected(chi2_per_dof, analysis::kChi2PerDofRejected) ? fmt("%.3f", v)
                                                                                             : value_se(v, se);
      };
      const auto verdict = [](double chi2_per_dof) {
        return analysis::model_rejected(chi2_per_dof, analysis::kChi2PerDofRejected)
                   ? std::string(" (model rejected)")
                   : std::string();
      };
      md << "Both fits over the " << f.directions << " directions (errors: bootstrap over samples, "
                << "docs/error-calibration.md): isotropic nu = " << constant(iso.nu, iso.se_bootstrap, iso.chi2_per_dof)
                << ", chi2/dof " << fmt("%.2f", iso.chi2_per_dof) << verdict(iso.chi2_per_dof)
                << "; orthotropic C11/C33 = " << constant(o.c11, o.c11_se, o.chi2_per_dof)
                << ", C13/C33 = " << constant(o.c13, o.c13_se, o.chi2_per_dof)
                << ", C55/C33 = " << constant(o.c55, o.c55_se, o.chi2_per_dof) << ", chi2/dof "
                << fmt("%.2f", o.chi2_per_dof) << verdict(o.chi2_per_dof) << ".\n\n";
    }
    md << "| theta | overloads linear | h sigma_zz max | iso | ortho | h sigma_xz max | iso | ortho | "
                 "h sigma_xz min | iso | ortho |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& [theta, d] : by_theta)
      md << "| " << params::format_number(theta) << " | " << d.overloads << " of " << d.total << " | "
                << value_se(d.measured.zz_max.value, d.measured.zz_max.value_se) << " | "
                << fmt("%.3f", d.isotropic.zz_max.value) << " | " << fmt("%.3f", d.orthotropic.zz_max.value) << " | "
                << value_se(d.measured.xz_max.value, d.measured.xz_max.value_se) << " | "
                << fmt("%.3f", d.isotropic.xz_max.value) << " | " << fmt("%.3f", d.orthotropic.xz_max.value) << " | "
                << value_se(d.measured.xz_min.value, d.measured.xz_min.value_se) << " | "
                << fmt("%.3f", d.isotropic.xz_min.value) << " | " << fmt("%.3f", d.orthotropic.xz_min.value) << " |\n";
    md << "\nPositions x / h:\n\n| theta | sigma_zz max | iso | ortho | sigma_xz max | iso | ortho | "
                 "sigma_xz min | iso | ortho |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& [theta, d] : by_theta)
      md << "| " << params::format_number(theta) << " | "
                << position_se(d.measured.zz_max.x, d.measured.zz_max.x_se) << " | " << fmt("%.2f", d.isotropic.zz_max.x)
                << " | " << fmt("%.2f", d.orthotropic.zz_max.x) << " | "
                << position_se(d.measured.xz_max.x, d.measured.xz_max.x_se) << " | " << fmt("%.2f", d.isotropic.xz_max.x)
                << " | " << fmt("%.2f", d.orthotropic.xz_max.x) << " | "
                << position_se(d.measured.xz_min.x, d.measured.xz_min.x_se) << " | " << fmt("%.2f", d.isotropic.xz_min.x)
                << " | " << fmt("%.2f", d.orthotropic.xz_min.x) << " |\n";
  }

  // Superposition, per load point: R(+theta) + R(-theta) = 2 cos(theta) R(0) when the
  // response is linear in the force (no contact made, broken or sliding because of it).
  std::string rows, flagged_list;
  for (const auto& [prep, by_sample] : responses) {
    std::map<double, std::vector<std::pair<double, bool>>> residuals;  // theta -> (residual, linear)
    std::size_t listed = 0;
    for (const auto& [sample, by_theta] : by_sample) {
      const auto vertical = by_theta.find(0.0);
      if (vertical == by_theta.end()) continue;
      for (const auto& [theta, plus] : by_theta) {
        if (!(theta > 0.0)) continue;
        const auto minus = by_theta.find(-theta);
        if (minus == by_theta.end()) continue;
        const auto& v = vertical->second;
        if (plus.load_disc != v.load_disc || minus->second.load_disc != v.load_disc)
          throw Error::input("responses of one sample at different load points",
                             {.key = "load_points/disc", .value = prep + " sample " + std::to_string(sample),
                              .expected = "the same load points in every direction"});
        const double c = det::cos(theta * (det::pi / 180.0));
        const std::size_t nb = v.bottom_grains;
        for (std::size_t p = 0; p < v.load_points; ++p) {
          const auto row = [&](const std::vector<double>& a) {
            return std::vector<double>(a.begin() + p * nb, a.begin() + (p + 1) * nb);
          };
          const double r = superposition_residual(
              row(plus.delta_fx), row(plus.delta_fy), row(minus->second.delta_fx),
              row(minus->second.delta_fy), row(v.delta_fx), row(v.delta_fy), c);
          const bool linear = plus.linear[p] && minus->second.linear[p] && v.linear[p];
          residuals[theta].push_back({r, linear});
          if (!(r <= v.linearity_tolerance) && listed < 12) {
            ++listed;
            flagged_list += "- " + prep + ", sample " + std::to_string(sample) + ", load point " + std::to_string(p) +
                            ", theta +-" + params::format_number(theta) + ": residual " + fmt("%.3g", r) +
                            (linear ? " (each direction passed the overload audit)" : "") + "\n";
          }
        }
      }
    }
    const double tolerance = by_sample.begin()->second.begin()->second.linearity_tolerance;
    for (auto& [theta, list] : residuals) {
      std::vector<double> all;
      std::size_t flagged = 0, linear = 0, flagged_linear = 0;
      for (const auto& [r, lin] : list) {
        all.push_back(r);
        const bool bad = !(r <= tolerance);
        flagged += bad;
        linear += lin;
        flagged_linear += bad && lin;
      }
      std::sort(all.begin(), all.end());
      const double median = all.size() % 2 ? all[all.size() / 2] : 0.5 * (all[all.size() / 2 - 1] + all[all.size() / 2]);
      rows += "| " + prep + " | " + params::format_number(theta) + " | " + std::to_string(all.size()) + " | " +
              std::to_string(flagged) + " | " + fmt("%.3g", median) + " | " + fmt("%.3g", all.back()) + " | " +
              std::to_string(linear) + " | " + std::to_string(flagged_linear) + " |\n";
    }
  }
  md << "\n## Superposition of +theta and -theta\n\n";
  if (rows.empty()) {
    md << "No direction of the sweep has its mirror image -theta and the vertical beside it: no test.\n";
    out.markdown = md.str();
    return out;
  }
  md << "Per load point, the residual max |R(+theta) + R(-theta) - 2 cos(theta) R(0)| / max |R(0)| over the "
               "bottom grains' force changes; zero for a linear response. Flagged: residual above the workflow's "
               "linearity tolerance. \"linear\": the load points that the overload audit found linear in all three "
               "directions.\n\n"
               "| preparation | theta | load points | flagged | median residual | largest | linear | flagged of linear |\n"
               "|---|---|---|---|---|---|---|---|\n"
            << rows;
  if (!flagged_list.empty()) md << "\nFlagged load points (at most 12 per preparation):\n\n" << flagged_list;
  out.markdown = md.str();
  return out;
}

}  // namespace gsr::report
