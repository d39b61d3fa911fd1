// report: report.md of a workflow (--in every packing.h5, profile-*.h5 and fit.h5; --out
// runs/W/report.md): paper vs measured, figures, parameter files (--params-dir) and the
// content checksums of the inputs; with --html, the same as a page for a browser. lib/report/study_report.hpp. The figures themselves
// are drawn by the make rules (scripts/plot-figure*.gp).
#include <iostream>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/workflow.hpp"
#include "report/report_html.hpp"
#include "report/study_report.hpp"
#include "stage/scaffold.hpp"

int main(int argc, char** argv) {
  std::string params_dir, html;
  bool headline = false;
  const gsr::stage::Spec spec{.name = "report",
                              .summary = "report.md: paper vs measured, figures, parameters, input checksums",
                              .inputs_help = "packing.h5, profile-<dir>.h5 and fit.h5 files",
                              .min_inputs = 1,
                              .needs_params = false,
                              .needs_output = false,
                              .add_options = [&](auto& o) {
                                o.add_options()("params-dir", gsr::stage::po::value(&params_dir),
                                                "folder of the workflow's parameter files, listed with their SHA-256")(
                                    "html", gsr::stage::po::value(&html),
                                    "also write the report as an HTML page here (beside --out: it shows the figures)")(
                                    "headline", gsr::stage::po::bool_switch(&headline),
                                    "print only the GG / RL shear-maximum ratio and its verdict (--in both fit.h5)");
                              },
      .example = "report --params runs/quick/params/report.yaml"
                  " --in runs/quick/*/s0*/packing.h5 runs/quick/*/profile-*.h5 runs/quick/*/fit.h5"
                  " --params-dir runs/quick/params --html runs/quick/report.html --out runs/quick/report.md"};
  return gsr::stage::run(argc, argv, spec, [&](gsr::stage::Context& ctx) {
    if (headline) {
      std::cout << gsr::report::headline_of_fits(ctx.inputs) << "\n";
      return;
    }
    if (ctx.params_file.empty()) throw gsr::Error::input("missing option", {.key = "--params", .expected = "report.yaml"});
    if (ctx.output.empty()) throw gsr::Error::input("missing option", {.key = "--out", .expected = "report.md"});
    const auto params = ctx.load_params<gsr::ReportStageParams>();
    gsr::report::StudyInputs in{.workflow = params.workflow, .workflow_file = params.workflow_file,
                                .run = params.run, .artifacts = ctx.inputs,
                                .relative_to = ctx.output.parent_path()};
    if (!params_dir.empty()) {
      for (const auto& e : std::filesystem::directory_iterator(params_dir))
        if (e.path().extension() == ".yaml") in.parameter_files.push_back(e.path());
      std::sort(in.parameter_files.begin(), in.parameter_files.end());
    }
    ctx.check_output_path(ctx.output, "--out", false, in.parameter_files);
    if (!html.empty()) {
      ctx.check_output_path(html, "--html", false, in.parameter_files);
      std::error_code a, b;
      if (std::filesystem::weakly_canonical(html, a) == std::filesystem::weakly_canonical(ctx.output, b) && !a && !b)
        throw gsr::Error::input("--html names the --out file", {.key = "--html", .value = html, .expected = "another file"});
    }
    const std::string report = gsr::report::study_report(in);
    if (!html.empty()) {
      gsr::write_text(html, gsr::report::report_html(report));
      ctx.log.info("wrote " + html);
    }
    gsr::write_text(ctx.output, report);
    ctx.log.info("wrote " + ctx.output.string());
  });
}
