// coarse-grain: the bottom stress response profiles sigma_zz(x), sigma_xz(x) of one
// preparation and load direction from the response-<dir>.h5 of all its samples (--in ...)
// -> profile-<dir>.h5, by the paper's window sum (lib/formats/response_profile.hpp). Only
// the overloads the audit kept in the linear regime enter; the excluded count is recorded.
#include <cstdio>

#include "artifact/types.hpp"
#include "core/workflow.hpp"
#include "formats/profile_artifact.hpp"
#include "formats/response_profile.hpp"
#include "stage/scaffold.hpp"

int main(int argc, char** argv) {
  bool all_overloads = false;
  const gsr::stage::Spec spec{.name = "coarse-grain",
                              .summary = "stress response profiles of one preparation and direction -> profile-<dir>.h5",
                              .inputs_help = "response-<dir>.h5 of every sample (same preparation and direction)",
                              .min_inputs = 1,
                              .add_options = [&](auto& o) {
                                o.add_options()("all-overloads", gsr::stage::po::bool_switch(&all_overloads),
                                                "diagnostic: keep the overloads flagged non-linear too");
                              },
      .example = "coarse-grain --params runs/quick/params/coarse-grain.yaml"
                  " --in runs/quick/rain-like/s0*/response-0deg.h5 --out runs/quick/rain-like/profile-0deg.h5"};
  return gsr::stage::run(argc, argv, spec, [&](gsr::stage::Context& ctx) {
    const auto params = ctx.load_params<gsr::CoarseGrainStageParams>().coarse_grain;
    const auto r = gsr::analysis::profile_of_responses(ctx.inputs, params, all_overloads);
    gsr::artifact::ArtifactWriter out(ctx.output, gsr::artifact::kProfileType,
                                      {.stage = "coarse-grain",
                                       .parameters = gsr::params::canonical_text(gsr::CoarseGrainStageParams{params}),
                                       .inputs = ctx.inputs});
    gsr::analysis::write_profile(out, r.header, r.grid, r.profile);
    out.commit();
    char lengths[64];  // for the reader: 4 digits (the artifact has every digit)
    std::snprintf(lengths, sizeof lengths, "h %.4g, l %.4g", r.header.layer_thickness, r.header.window);
    ctx.log.info(r.header.preparation + " " + gsr::params::format_number(r.header.direction_deg) +
                 " deg: " + std::to_string(r.profile.overloads) + " overloads (" +
                 std::to_string(r.header.overloads_excluded) + " excluded), " + lengths);
  });
}
