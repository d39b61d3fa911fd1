// profile-table: the response profiles (profile-<dir>.h5 files, --in ...) as text tables
// for gnuplot, <out>/<preparation>-<dir>.dat, and a Markdown summary on stdout; fit.h5
// inputs (elastic-fit) add <preparation>-fit-<dir>.dat theory curves and a table of nu
// (report/profile_table.hpp).
#include <iostream>

#include "core/files.hpp"
#include "report/profile_table.hpp"
#include "stage/scaffold.hpp"

int main(int argc, char** argv) {
  const gsr::stage::Spec spec{.name = "profile-table",
                              .summary = "gnuplot tables and a summary of profile-<dir>.h5 files",
                              .inputs_help = "profile-<dir>.h5 files",
                              .min_inputs = 1,
                              .needs_params = false,
      .output_is_folder = true,
      .example = "profile-table --in runs/quick/*/profile-*.h5"
                  " --out runs/quick/profiles > runs/quick/profiles.md"};
  return gsr::stage::run(argc, argv, spec, [](gsr::stage::Context& ctx) {
    // Every input is read and checked before a table is written: a bad input leaves the
    // folder as it was.
    const gsr::report::ProfileTables t = gsr::report::profile_tables(ctx.inputs);
    for (const auto& [name, text] : t.tables) gsr::write_text_if_changed(ctx.output / name, text);
    std::cout << t.summary;
  });
}
