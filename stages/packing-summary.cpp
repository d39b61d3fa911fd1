// packing-summary: statistics over equilibrated packings (--in packing.h5...): a Markdown
// table of phi, Z, h, steps and fabric per preparation (mean +- standard error over
// samples) on stdout, and per preparation the sample-averaged angle distributions
// (figure 6) as <out>/<preparation>-angles.dat for gnuplot. --bands N: instead, phi, Z and
// fabric in N height bands per preparation (report/packing_table.hpp).
#include <iostream>

#include "core/files.hpp"
#include "report/packing_table.hpp"
#include "stage/scaffold.hpp"

int main(int argc, char** argv) {
  int bands = 0;
  const gsr::stage::Spec spec{.name = "packing-summary",
                              .summary = "table and angle distributions over packing.h5 files",
                              .inputs_help = "packing.h5 files",
                              .min_inputs = 1,
                              .needs_params = false,
      .add_options = [&](auto& o) {
        o.add_options()("bands", gsr::stage::po::value(&bands),
                        "instead: phi, Z and fabric in this many height bands, as Markdown");
      },
      .output_is_folder = true,
      .example = "packing-summary --in runs/quick/*/s0*/packing.h5"
                  " --out runs/quick/summary > runs/quick/packings.md"};
  return gsr::stage::run(argc, argv, spec, [&](gsr::stage::Context& ctx) {
    if (bands > 0) {
      std::cout << gsr::report::band_table(ctx.inputs, bands);
      return;
    }
    const auto summaries = gsr::report::summarize_packings(ctx.inputs);
    std::cout << gsr::report::markdown_table(summaries);
    for (const auto& [prep, summary] : summaries)
      gsr::write_text_if_changed(ctx.output / (prep + "-angles.dat"), gsr::report::angle_table(summary));
  });
}
