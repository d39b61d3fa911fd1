// The plan step: turns a workflow file into the per-stage parameter files and the list
// of make targets (runs/<workflow>/params/*.yaml and runs/<workflow>/plan.mk).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/workflow.hpp"

namespace gsr::pipeline {

struct PlanResult {
  std::vector<std::filesystem::path> written;    // files whose content changed
  std::vector<std::filesystem::path> unchanged;  // files left untouched
  // per file of `written` that existed before: its keys that changed (key_changes.hpp)
  std::vector<std::vector<std::string>> changes;
};

// The make fragment listing the workflow's samples, preparations and directions.
std::string plan_makefile(const Workflow& workflow);

// Writes every parameter file and plan.mk under `run_dir`, each only if its content
// changed, so make reruns exactly the stages whose parameters changed.
PlanResult write_plan(const Workflow& workflow, const std::filesystem::path& run_dir);

}  // namespace gsr::pipeline
