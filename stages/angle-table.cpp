// angle-table: the load-angle sweep (make angles) as tables (lib/report/angle_sweep.hpp).
// --in: the sweep's profile-<dir>.h5 of every preparation, their fit-sweep.h5 and the
// response-<dir>.h5 of every sample. Writes the gnuplot tables into --out (a folder) once
// every input has been read and checked; prints angles.md.
#include <iostream>

#include "core/files.hpp"
#include "formats/schemas.hpp"
#include "report/angle_sweep.hpp"
#include "stage/scaffold.hpp"

int main(int argc, char** argv) {
  const gsr::stage::Spec spec{
      .name = "angle-table",
      .summary = "tables of the load-angle sweep: peaks against theta, both elasticity fits, superposition test",
      .inputs_help = "profile-<dir>.h5, fit-sweep.h5 and response-<dir>.h5 files of the sweep",
      .min_inputs = 1,
      .needs_params = false,
      .output_help = "folder for the gnuplot tables", .output_is_folder = true,
      .example = "angle-table --in runs/ci/*/profile-*.h5 runs/ci/*/fit-sweep.h5 runs/ci/*/s*/response-*.h5"
                 " --out runs/ci/angles > runs/ci/angles.md"};
  return gsr::stage::run(argc, argv, spec, [](gsr::stage::Context& ctx) {
    std::vector<gsr::artifact::ArtifactReader> readers;
    readers.reserve(ctx.inputs.size());
    for (const auto& path : ctx.inputs) readers.push_back(gsr::formats::open_any(path));
    const gsr::report::AngleSweepOutput sweep = gsr::report::angle_sweep(readers);
    for (const auto& [name, text] : sweep.tables) gsr::write_text_if_changed(ctx.output / name, text);
    std::cout << sweep.markdown;
  });
}
