// stiffness-table: the stiffness measured on the packings' contact networks, from the
// stiffness.h5 of network-stiffness (--in; any preparations) and optionally profile-<dir>.h5
// files of the same preparations, as Markdown on stdout (report/stiffness_table.hpp): a
// table per packing and, per preparation, the ratios C11/C33, C13/C33, C55/C33 (mean +-
// standard error over samples) that orthotropic elasticity takes (docs/elastic-theory.md,
// section 11), and the chi2 per point of the profiles it predicts with them. --bands: the
// stiffness profile of network-stiffness --bands artifacts instead, and with profiles
// graded elasticity against them (report/graded_table.hpp).
#include <iostream>

#include "report/stiffness_table.hpp"
#include "stage/scaffold.hpp"

int main(int argc, char** argv) {
  bool bands = false;
  const gsr::stage::Spec spec{.name = "stiffness-table",
                              .summary = "the stiffness tables of the packings' stiffness.h5",
                              .inputs_help = "stiffness.h5 files, and profile-<dir>.h5 files for the predictions",
                              .min_inputs = 1,
                              .needs_params = false,
                              .needs_output = false,
                              .add_options = [&](auto& o) {
                                o.add_options()("bands", gsr::stage::po::bool_switch(&bands),
                                                "the stiffness profile (inputs: network-stiffness --bands artifacts; with profiles: graded elasticity)");
                              },
                              .example = "stiffness-table --in runs/paper/*/s0*/stiffness.h5"};
  return gsr::stage::run(argc, argv, spec, [&](gsr::stage::Context& ctx) {
    const auto warn = [&](const std::string& m) { ctx.log.warn(m); };
    std::cout << (bands ? gsr::report::stiffness_profile_table(ctx.inputs, warn)
                        : gsr::report::stiffness_table(ctx.inputs, warn));
  });
}
