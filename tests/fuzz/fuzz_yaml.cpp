// libFuzzer target: the YAML readers -- a workflow file (GSR_FUZZ_YAML_WORKFLOW: the
// plan's whole reading, load_workflow, the stage parameter files and the Makefile it
// writes) or a stage's parameter file (every stage's parameter struct on the same text).
// A text is either accepted or refused with a bad-input gsr::Error naming the file; a
// crash, a hang (libFuzzer's -timeout), an internal error or another exception is a
// finding, and so is an accepted text whose canonical form does not read back as itself.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "core/params.hpp"
#include "core/workflow.hpp"
#include "pipeline/plan.hpp"
#include "fuzz/finding.hpp"

namespace {

std::filesystem::path work_file;

// Accepted parameters write a canonical text that reads back as the same parameters.
template <class Params>
void check_round_trip(const Params& p) {
  const std::string text = gsr::params::canonical_text(p);
  std::string again;
  try {
    again = gsr::params::canonical_text(
        gsr::params::from_yaml<Params>(gsr::params::load_yaml_text(text.empty() ? "{}" : text, "canonical"), "canonical"));
  } catch (const gsr::Error& e) {
    gsr::fuzz::finding("yaml", "canonical text refused when read back: " + std::string(e.what()) + "\n" + text);
  }
  if (again != text) gsr::fuzz::finding("yaml", "canonical text does not read back as itself:\n" + text + "---\n" + again);
}

#ifdef GSR_FUZZ_YAML_WORKFLOW
void read_text(const std::string& text) {
  {
    std::ofstream out(work_file, std::ios::binary | std::ios::trunc);
    out << text;
  }
  const gsr::Workflow w = gsr::load_workflow(work_file);
  (void)gsr::pipeline::plan_makefile(w);
  for (const gsr::StageParamFile& f : gsr::stage_param_files(w, "fuzz")) (void)f;
}
#else
template <class Params>
void read_as(const YAML::Node& root) {
  try {
    check_round_trip(gsr::params::from_yaml<Params>(root, work_file.string()));
  } catch (const gsr::Error& e) {
    if (e.kind() != gsr::ErrorKind::bad_input) throw;
    if (e.context().file.find(work_file.string()) != 0) throw;
  }
}

void read_text(const std::string& text) {
  const YAML::Node root = gsr::params::load_yaml_text(text, work_file.string());
  read_as<gsr::PrepareParams>(root);
  read_as<gsr::EquilibrateParams>(root);
  read_as<gsr::OverloadStageParams>(root);
  read_as<gsr::CoarseGrainStageParams>(root);
  read_as<gsr::ElasticFitStageParams>(root);
  read_as<gsr::ReportStageParams>(root);
}
#endif

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* tmp = std::getenv("TMPDIR");
  work_file = std::filesystem::path(tmp && *tmp ? tmp : "/tmp") / ("gsr-fuzz-" + std::to_string(::getpid()) + ".yaml");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  gsr::fuzz::expect_accepted_or_refused("yaml", work_file, [&] { read_text(text); });
  return 0;
}
