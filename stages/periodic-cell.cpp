// periodic-cell: whether the layer's C13 != C31 comes from the clamps that impose the two
// strains (response/periodic_cell.hpp): for each packing.h5 (--in), the layer measured
// through its clamps, and a gravity-free cell periodic in x and y made of its mobile grains
// measured without clamps and as a clamped slab; the tables (report/periodic_cell_table.hpp)
// as Markdown on stdout. Each cell's random start is seeded from the packing's own seed;
// --cell frictional compresses it with the layer's friction.
#include <iostream>

#include "artifact/types.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "core/workflow.hpp"
#include "formats/engine_artifact.hpp"
#include "formats/schemas.hpp"
#include "report/periodic_cell_table.hpp"
#include "stage/scaffold.hpp"

int main(int argc, char** argv) {
  unsigned jobs = 1;
  std::string cell = "frictionless";
  const gsr::stage::Spec spec{.name = "periodic-cell",
                              .summary = "C13 against C31: the layers and gravity-free periodic cells of their grains",
                              .inputs_help = "packing.h5 files",
                              .min_inputs = 1,
                              .needs_params = false,
                              .needs_output = false,
                              .add_options = [&](auto& o) {
                                o.add_options()("jobs", gsr::stage::po::value(&jobs),
                                                "packings measured at a time (default 1; the same bits for any)")(
                                    "cell", gsr::stage::po::value(&cell),
                                    "frictionless (default) or frictional: how the periodic cell is compressed");
                              },
                              .example = "periodic-cell --jobs 2 --in runs/paper/*/s0*/packing.h5 > periodic-cell.md"};
  return gsr::stage::run(argc, argv, spec, [&](gsr::stage::Context& ctx) {
    if (cell != "frictionless" && cell != "frictional")
      throw gsr::Error::input("unknown cell compression", {.key = "--cell", .value = cell, .expected = "frictionless or frictional"});
    std::vector<gsr::report::ClampTestRow> rows;
    std::vector<gsr::response::ClampTestInput> inputs;
    for (const auto& path : ctx.inputs) {  // read first: the HDF5 library is not thread-safe
      const auto in = gsr::formats::open(path, gsr::artifact::kPackingType);
      (void)gsr::dem::read_engine(in);  // the engine's own checks of the snapshot, naming the file
      rows.push_back({in.choice("preparation", gsr::kPreparations), gsr::sample_tag(in.integer("sample")), {}});
      inputs.push_back({path.string(), gsr::dem::read_snapshot(in), gsr::dem::read_engine_params(in),
                        gsr::derive_seed(in.unsigned_integer("seed"), {"periodic-cell"}), cell == "frictional"});
    }
    const std::vector<gsr::response::ClampTest> tests = gsr::response::clamp_tests(inputs, jobs);
    for (std::size_t k = 0; k < rows.size(); ++k) rows[k].test = tests[k];
    std::cout << gsr::report::periodic_cell_table(rows);
  });
}
