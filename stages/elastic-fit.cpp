// elastic-fit: the elasticity fits of one preparation's response profiles
// (--in profile-<dir>.h5 ...) -> fit.h5: the plane-strain Poisson ratio nu of isotropic
// elasticity from the vertical-load profile alone and from all directions jointly, each
// with its uncertainty (chi^2 curvature and bootstrap over samples) and chi^2 per degree
// of freedom; the three stiffness ratios of orthotropic elasticity from all directions
// jointly (bootstrap errors, chi^2 per degree of freedom); the theory curves of each fit.
// The fits: lib/analysis/preparation_fits.hpp; the artifact: lib/formats/fit_artifact.hpp.
//
// --predict: no fit; the theory's bottom profiles for --theta --h --window --period and
// the medium (--model isotropic --nu, or --model orthotropic --c11 --c13 --c33 --c55) as
// CSV on stdout (x_over_h,h_sigma_zz,h_sigma_xz; x/h from -3 to 3 by 0.05 unless --x;
// lib/analysis/theory_profile.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <utility>

#include "analysis/preparation_fits.hpp"
#include "analysis/theory_profile.hpp"
#include "artifact/reader.hpp"
#include "artifact/types.hpp"
#include "artifact/writer.hpp"
#include "core/error.hpp"
#include "core/workflow.hpp"
#include "formats/fit_artifact.hpp"
#include "formats/profile_artifact.hpp"
#include "stage/scaffold.hpp"

int main(int argc, char** argv) {
  bool predict = false;
  gsr::analysis::TheoryRequest pr;
  const gsr::stage::Spec spec{
      .name = "elastic-fit",
      .summary = "fit isotropic elasticity (nu) to one preparation's profile-<dir>.h5 files -> fit.h5",
      .inputs_help = "profile-<dir>.h5 of one preparation (not with --predict)",
      .needs_params = false,
      .needs_output = false,
      .add_options = [&](auto& o) {
        namespace po = gsr::stage::po;
        o.add_options()("predict", po::bool_switch(&predict), "print the theory as CSV instead of fitting")(
            "model", po::value(&pr.model), "isotropic (--nu, the default) or orthotropic (--c11 --c13 --c33 --c55) (--predict)")(
            "nu", po::value(&pr.nu), "plane-strain Poisson ratio (--predict, isotropic)")(
            "c11", po::value<double>()->notifier([&](double v) { pr.c11 = v; }), "stiffness xx-xx (--predict, orthotropic; only ratios matter)")(
            "c13", po::value<double>()->notifier([&](double v) { pr.c13 = v; }), "stiffness xx-zz (--predict, orthotropic)")(
            "c33", po::value<double>()->notifier([&](double v) { pr.c33 = v; }), "stiffness zz-zz, z vertical (--predict, orthotropic)")(
            "c55", po::value<double>()->notifier([&](double v) { pr.c55 = v; }), "shear stiffness (--predict, orthotropic)")(
            "theta", po::value(&pr.theta_deg), "load angle from the vertical, degrees (--predict)")(
            "h", po::value(&pr.h), "layer thickness (--predict)")(
            "window", po::value(&pr.window), "coarse-graining window l, same units as h (--predict)")(
            "period", po::value(&pr.period), "horizontal period W (0: infinite layer) (--predict)")(
            "x", po::value(&pr.x_over_h)->multitoken(), "x/h values (--predict; default -3..3 by 0.05)");
      },
      .example = "elastic-fit --params runs/quick/params/elastic-fit.yaml"
                  " --in runs/quick/rain-like/profile-*.h5 --out runs/quick/rain-like/fit.h5"};
  return gsr::stage::run(argc, argv, spec, [&](gsr::stage::Context& ctx) {
    if (predict) {
      const gsr::analysis::TheoryProfile t = gsr::analysis::theory_profile(pr);
      std::printf("x_over_h,h_sigma_zz,h_sigma_xz\n");
      for (std::size_t k = 0; k < t.x_over_h.size(); ++k)
        std::printf("%.6g,%.17g,%.17g\n", t.x_over_h[k], t.h_sigma_zz[k], t.h_sigma_xz[k]);
      return;
    }
    if (ctx.params_file.empty()) throw gsr::Error::input("missing option", {.key = "--params", .expected = "a parameter file"});
    if (ctx.output.empty()) throw gsr::Error::input("missing option", {.key = "--out", .expected = "fit.h5"});
    if (ctx.inputs.empty()) throw gsr::Error::input("missing option", {.key = "--in", .expected = "profile-<dir>.h5 files"});
    const auto params = ctx.load_params<gsr::ElasticFitStageParams>();
    const gsr::analysis::ProfilesForFit read = gsr::analysis::read_profiles_for_fit(ctx.inputs);
    const auto& inputs = read.sampled;
    const std::string& preparation = read.preparation;
    const gsr::analysis::PreparationFits fits = gsr::analysis::fit_preparation(
        inputs, params.elastic_fit, static_cast<std::uint64_t>(params.seed), preparation, ctx.inputs[0].string());
    gsr::artifact::ArtifactWriter out(ctx.output, gsr::artifact::kFitType,
                                      {.stage = "elastic-fit",
                                       .parameters = gsr::params::canonical_text(params),
                                       .seed = static_cast<std::uint64_t>(params.seed),
                                       .inputs = ctx.inputs});
    out.attribute("preparation", preparation);
    for (std::size_t k = 0; k < inputs.size(); ++k)
      out.attribute("errors_" + gsr::direction_tag(inputs[k].profile.theta_deg), read.errors[k]);
    gsr::analysis::write_fits(out, fits);
    out.commit();
    ctx.log.info(fits.summary);
  });
}
