// The plan step: turns a workflow file into the per-stage parameter files and the list
// of make targets (runs/<workflow>/params/*.yaml and runs/<workflow>/plan.mk).
#pragma once

#include <cstdint>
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

// A part of the workflow's DAG (plan --samples, --preparations, --directions; make SAMPLES=,
// PREPARATIONS=, DIRECTIONS=): plan.mk lists only these, in the workflow's order; the
// parameter files stay those of the whole workflow. Empty lists: all of them.
struct PlanSubset {
  std::vector<std::int64_t> samples;
  std::vector<std::string> preparations;
  std::vector<double> directions_deg;  // of the workflow's load directions
  bool empty() const { return samples.empty() && preparations.empty() && directions_deg.empty(); }
};

// Reads the three options against the workflow: samples "4" (the first 4) or a list
// "1,3,5-8"; preparations "rain-like,grain-by-grain"; directions "0,45" (degrees). A value
// the workflow does not have is a bad-input gsr::Error naming the option.
PlanSubset parse_subset(const Workflow& workflow, const std::string& samples, const std::string& preparations,
                        const std::string& directions);

// The make fragment listing the workflow's (or the subset's) samples, preparations and
// directions.
std::string plan_makefile(const Workflow& workflow, const PlanSubset& subset = {});

// The file that records which samples, preparations and directions the profiles, fits,
// tables and report of a run folder were last planned from, once a subset has been
// planned there (the DAG's aggregates depend on it, so that a change of subset reruns
// them): <run_dir>/subset.txt. Absent in a folder that was only ever planned whole.
inline constexpr const char* kSubsetFile = "subset.txt";

// Writes every parameter file and plan.mk under `run_dir` (and the subset record, with a
// subset or where one exists), each only if its content changed, so make reruns exactly the
// stages whose parameters changed.
PlanResult write_plan(const Workflow& workflow, const std::filesystem::path& run_dir, const PlanSubset& subset = {});

}  // namespace gsr::pipeline
