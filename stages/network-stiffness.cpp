// network-stiffness: the plane-strain stiffness of one packing measured on its contact
// network (response/network_stiffness.hpp), with nothing fitted: the whole layer and each
// half of it, or with --bands N the stiffness in N height bands, the clamps away from them
// (--clamp: their thickness; --margin: the bands' distance from them) -> stiffness.h5
// (formats/stiffness_artifact.hpp), which stiffness-table reads.
#include "artifact/types.hpp"
#include "core/params.hpp"
#include "core/workflow.hpp"
#include "formats/engine_artifact.hpp"
#include "formats/schemas.hpp"
#include "formats/stiffness_artifact.hpp"
#include "stage/scaffold.hpp"

int main(int argc, char** argv) {
  int bands = 0;
  gsr::response::StiffnessOptions options;
  const gsr::stage::Spec spec{.name = "network-stiffness",
                              .summary = "the stiffness of one packing measured on its contact network -> stiffness.h5",
                              .inputs_help = "packing.h5",
                              .min_inputs = 1,
                              .max_inputs = 1,
                              .needs_params = false,
                              .add_options = [&](auto& o) {
                                namespace po = gsr::stage::po;
                                o.add_options()("bands", po::value(&bands),
                                                "instead: the stiffness in this many height bands")(
                                    "clamp", po::value(&options.clamp_over_d),
                                    "the clamped layers' thickness, mean diameters (default 3)")(
                                    "margin", po::value(&options.margin_over_d),
                                    "the stress measured this far inside the clamps, mean diameters (default 2)");
                              },
                              .example = "network-stiffness --in runs/paper/rain-like/s01/packing.h5"
                                         " --out runs/paper/rain-like/s01/stiffness.h5"};
  return gsr::stage::run(argc, argv, spec, [&](gsr::stage::Context& ctx) {
    const auto in = gsr::formats::open(ctx.inputs[0], gsr::artifact::kPackingType);
    (void)gsr::dem::read_engine(in);  // the engine's own checks of the snapshot, naming the file
    const gsr::response::PackingStiffness measured = gsr::response::measure_packing_stiffness(
        gsr::dem::read_snapshot(in), gsr::dem::read_engine_params(in), bands, options);
    const std::string options_text = "bands: " + std::to_string(bands) +
                                     "\nclamp_over_d: " + gsr::params::format_number(options.clamp_over_d) +
                                     "\nmargin_over_d: " + gsr::params::format_number(options.margin_over_d) + "\n";
    gsr::artifact::ArtifactWriter out(ctx.output, gsr::artifact::kStiffnessType,
                                      {.stage = "network-stiffness", .parameters = options_text, .inputs = ctx.inputs});
    gsr::response::write_stiffness(out, in.choice("preparation", gsr::kPreparations), in.integer("sample"), measured);
    out.commit();
    if (bands == 0 && measured.whole.measured && !measured.whole.stiffness.converged)
      ctx.log.warn(ctx.inputs[0].string() + ": a polish did not reach its tolerance");
    if (bands > 0 && !measured.profile.converged)
      ctx.log.warn(ctx.inputs[0].string() + ": a polish did not reach its tolerance");
  });
}
