// network-stiffness: the plane-strain stiffness of each packing measured on its contact
// network (response/network_stiffness.hpp), with nothing fitted. --in: packing.h5 files
// (any preparations) and, optionally, profile-<dir>.h5 files of the same preparations.
// Prints a Markdown table per packing and, per preparation, the ratios C11/C33, C13/C33,
// C55/C33 (mean +- standard error over samples) that orthotropic elasticity takes
// (docs/elastic-theory.md, section 11), and the chi2 per point of the profiles that
// orthotropic elasticity predicts with those ratios against the measured ones.
// --bands N: instead, the stiffness in N height bands of each packing, the clamps away
// from them (--clamp: their thickness; --margin: the bands' distance from them), per band
// the mean over samples.
#include <iostream>

#include "report/stiffness_table.hpp"
#include "stage/scaffold.hpp"

int main(int argc, char** argv) {
  int bands = 0;
  double clamp_over_d = 3.0, margin_over_d = 2.0;
  const gsr::stage::Spec spec{.name = "network-stiffness",
                              .summary = "the stiffness of each packing measured on its contact network",
                              .inputs_help = "packing.h5 files, and profile-<dir>.h5 files for the predictions",
                              .min_inputs = 1,
                              .needs_params = false,
                              .needs_output = false,
                              .add_options = [&](auto& o) {
                                namespace po = gsr::stage::po;
                                o.add_options()("bands", po::value(&bands),
                                                "instead: the stiffness in this many height bands (packings only)")(
                                    "clamp", po::value(&clamp_over_d),
                                    "with --bands: the clamped layers' thickness, mean diameters (default 3)")(
                                    "margin", po::value(&margin_over_d),
                                    "with --bands: the bands begin this far inside the clamps, mean diameters (default 2)");
                              },
                              .example = "network-stiffness --in runs/paper/*/s0*/packing.h5"};
  return gsr::stage::run(argc, argv, spec, [&](gsr::stage::Context& ctx) {
    const auto warn = [&](const std::string& m) { ctx.log.warn(m); };
    if (bands > 0) std::cout << gsr::report::stiffness_profile_table(ctx.inputs, bands, clamp_over_d, margin_over_d, warn);
    else std::cout << gsr::report::stiffness_table(ctx.inputs, warn);
  });
}
