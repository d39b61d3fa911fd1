#include "pipeline/plan.hpp"

#include "core/files.hpp"

namespace gsr::pipeline {

std::string plan_makefile(const Workflow& w) {
  // Appends piece by piece: g++ 12 reports a bogus -Wrestrict on chained concatenation.
  std::string text = "# Written by the plan stage from workflow '";
  text += w.name;
  text += "'; do not edit.\nPLAN_WORKFLOW := ";
  text += w.name;
  text += "\nPLAN_PREPARATIONS :=";
  for (const auto& p : w.preparations) text.append(" ").append(p);
  text += "\nPLAN_SAMPLES :=";
  for (std::int64_t s = 1; s <= w.samples; ++s) text.append(" ").append(sample_tag(s));
  text += "\nPLAN_DIRECTIONS :=";
  for (double d : w.load_directions_deg) text.append(" ").append(direction_tag(d));
  text += "\n";
  return text;
}

PlanResult write_plan(const Workflow& workflow, const std::filesystem::path& run_dir) {
  PlanResult result;
  const auto record = [&](const std::filesystem::path& path, const std::string& content) {
    (write_text_if_changed(path, content) ? result.written : result.unchanged).push_back(path);
  };
  for (const StageParamFile& file : stage_param_files(workflow))
    record(run_dir / "params" / (file.stem + ".yaml"), file.text);
  record(run_dir / "plan.mk", plan_makefile(workflow));
  return result;
}

}  // namespace gsr::pipeline
