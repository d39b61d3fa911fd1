#include "pipeline/plan.hpp"

#include <fstream>
#include <sstream>

#include "core/files.hpp"
#include "pipeline/key_changes.hpp"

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
  text += "\nPLAN_SWEEP_DIRECTIONS :=";
  for (double d : sweep_directions(w)) text.append(" ").append(direction_tag(d));
  text += "\n";
  return text;
}

PlanResult write_plan(const Workflow& workflow, const std::filesystem::path& run_dir) {
  PlanResult result;
  const auto record = [&](const std::filesystem::path& path, const std::string& content) {
    std::string before;
    if (std::ifstream in{path, std::ios::binary}) {
      std::ostringstream text;
      text << in.rdbuf();
      before = text.str();
    }
    if (!write_text_if_changed(path, content)) {
      result.unchanged.push_back(path);
      return;
    }
    result.written.push_back(path);
    const bool yaml = path.extension() == ".yaml";  // plan.mk is make syntax: no keys to name
    result.changes.push_back(before.empty() || !yaml ? std::vector<std::string>{} : key_changes(before, content));
  };
  const std::filesystem::path folder = run_dir.lexically_normal();
  const std::string run = (folder.has_filename() ? folder : folder.parent_path()).filename().string();
  for (const StageParamFile& file : stage_param_files(workflow, run))
    record(run_dir / "params" / (file.stem + ".yaml"), file.text);
  record(run_dir / "plan.mk", plan_makefile(workflow));
  return result;
}

}  // namespace gsr::pipeline
