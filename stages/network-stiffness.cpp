// network-stiffness: the plane-strain stiffness of each packing measured on its contact
// network (response/network_stiffness.hpp), with nothing fitted. --in: packing.h5 files
// (any preparations) and, optionally, profile-<dir>.h5 files of the same preparations.
// Prints a Markdown table per packing and, per preparation, the ratios C11/C33, C13/C33,
// C55/C33 (mean +- standard error over samples) that orthotropic elasticity takes
// (docs/elastic-theory.md, section 11), and the chi2 per point of the profiles that
// orthotropic elasticity predicts with those ratios against the measured ones.
#include <iostream>

#include "report/stiffness_table.hpp"
#include "stage/scaffold.hpp"

int main(int argc, char** argv) {
  const gsr::stage::Spec spec{.name = "network-stiffness",
                              .summary = "the stiffness of each packing measured on its contact network",
                              .inputs_help = "packing.h5 files, and profile-<dir>.h5 files for the predictions",
                              .min_inputs = 1,
                              .needs_params = false,
                              .needs_output = false,
                              .example = "network-stiffness --in runs/paper/*/s0*/packing.h5"};
  return gsr::stage::run(argc, argv, spec, [](gsr::stage::Context& ctx) {
    std::cout << gsr::report::stiffness_table(ctx.inputs, [&](const std::string& m) { ctx.log.warn(m); });
  });
}
