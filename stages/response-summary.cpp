// response-summary: one line per load point of response-<dir>.h5 files (--in ...): the
// linear-regime audit, the sum rules and the steps, as a whitespace table on stdout; for a
// static response with a dynamic audit, one comment line per audited load point
// (report/response_table.hpp).
#include <cstdio>

#include "core/files.hpp"
#include "formats/response_artifact.hpp"
#include "formats/schemas.hpp"
#include "report/response_table.hpp"
#include "stage/scaffold.hpp"

int main(int argc, char** argv) {
  std::string figure7;
  const gsr::stage::Spec spec{.name = "response-summary",
                              .summary = "audit and sum rules of response-<dir>.h5 files, one line per load point",
                              .inputs_help = "response-<dir>.h5 files",
                              .min_inputs = 1,
                              .needs_params = false,
                              .needs_output = false,
                              .add_options = [&](auto& o) {
                                o.add_options()("figure7", gsr::stage::po::value(&figure7),
                                                "also write the contact-force changes of the first input "
                                                "(its figure-7 load point) to this gnuplot table");
                              },
      .example = "response-summary --in runs/quick/*/s0*/response-*.h5"};
  return gsr::stage::run(argc, argv, spec, [&](gsr::stage::Context& ctx) {
    if (!figure7.empty()) ctx.check_output_path(figure7, "--figure7");
    if (!figure7.empty())
      gsr::write_text(figure7, gsr::report::figure7_table(gsr::formats::open(ctx.inputs[0], gsr::response::kResponseType)));
    std::fputs(gsr::report::response_summary(ctx.inputs).c_str(), stdout);
  });
}
