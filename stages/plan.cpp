// plan: validates a workflow file and writes the per-stage parameter files and plan.mk
// into the run folder, each only when its content changed.
#include <iostream>

#include "core/workflow.hpp"
#include "pipeline/plan.hpp"
#include "prep/model.hpp"
#include "stage/scaffold.hpp"

int main(int argc, char** argv) {
  gsr::stage::Spec spec{
      .name = "plan",
      .summary = "turn workflows/W.yaml (--params) into runs/W/params/*.yaml and runs/W/plan.mk (--out = runs/W)",
      .max_inputs = 0,
      .params_help = "the workflow file (workflows/W.yaml)",
      .output_help = "the run folder (runs/W): params/*.yaml and plan.mk", .output_is_folder = true,
      .example = "plan --params workflows/quick.yaml --out runs/quick --samples 1,2 --set contact.mu=0.4"};
  std::vector<std::string> overrides;
  std::string samples, preparations, directions;
  spec.add_options = [&](gsr::stage::po::options_description& o) {
    namespace po = gsr::stage::po;
    o.add_options()("set", po::value(&overrides)->composing(),
                    "section.key=value: a key of the workflow file replaced (repeatable; make SET=)")(
        "samples", po::value(&samples), "only these samples in plan.mk: a count (4) or a list (1,3,5-8); make SAMPLES=")(
        "preparations", po::value(&preparations), "only these preparations in plan.mk (rain-like); make PREPARATIONS=")(
        "directions", po::value(&directions), "only these load directions in plan.mk (degrees: 0,45); make DIRECTIONS=");
  };
  return gsr::stage::run(argc, argv, spec, [&](gsr::stage::Context& ctx) {
    const gsr::Workflow workflow = gsr::load_workflow(ctx.params_file, overrides);
    gsr::prep::normal_law_of(workflow.contact, ctx.params_file.string());  // known laws, before anything is written
    gsr::prep::tangential_law_of(workflow.contact, ctx.params_file.string());
    const auto subset = gsr::pipeline::parse_subset(workflow, samples, preparations, directions);
    const auto result = gsr::pipeline::write_plan(workflow, ctx.output, subset);
    for (std::size_t k = 0; k < result.written.size(); ++k) {
      std::string changed;
      for (const std::string& c : result.changes[k]) changed += (changed.empty() ? " (" : "; ") + c;
      ctx.log.info("wrote " + result.written[k].string() + (changed.empty() ? "" : changed + ")"));
    }
    ctx.log.debug(std::to_string(result.unchanged.size()) + " files unchanged");
  });
}
