// What every stage executable shares: the command line (--help, --version, --params,
// --in, --out, --log-level, plus the stage's own options), loading its parameters, and
// turning errors into exit codes (0 success, 2 bad input, 1 internal failure). A
// stage's main is then a few lines:
//
//   int main(int argc, char** argv) {
//     return gsr::stage::run(argc, argv, {.name = "prepare", .summary = "...",
//                                         .min_inputs = 0, .max_inputs = 0},
//                            [](gsr::stage::Context& ctx) { gsr::prep::run(ctx); });
//   }
#pragma once

#include <boost/program_options.hpp>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/params.hpp"
#include "stage/log.hpp"

namespace gsr::stage {

namespace po = boost::program_options;

struct Spec {
  std::string name;         // executable and artifact stage name
  std::string summary;      // one line for --help
  std::string inputs_help = "input artifact";
  std::size_t min_inputs = 0;
  std::size_t max_inputs = std::numeric_limits<std::size_t>::max();
  bool needs_params = true;
  bool needs_output = true;
  // Stage-specific options, added to the standard ones.
  std::function<void(po::options_description&)> add_options;
  std::string params_help = "stage parameter file (YAML, written by the plan)";
  std::string output_help = "output artifact (written to OUT.tmp, then renamed)";
  bool output_is_folder = false;  // --out names a folder the stage writes files into
  std::string example;  // one command line for --help
};

struct Context {
  const Spec& spec;
  std::filesystem::path params_file;
  std::vector<std::filesystem::path> inputs;
  std::filesystem::path output;
  Logger log;
  po::variables_map options;

  // Refuses (bad input, exit 2) an output path that would destroy something: one of the
  // inputs or the --params file, or the temporary PATH.tmp being one (by identity: device
  // and inode, through symlinks), or an existing path that is not a regular file (not a
  // folder, for `folder`). --out is checked before the body runs; a stage checks its other
  // outputs (--html, --figure7), and files it reads besides --in and --params
  // (`also_read`), with this before it writes anything.
  void check_output_path(const std::filesystem::path& path, const std::string& option, bool folder = false,
                         const std::vector<std::filesystem::path>& also_read = {}) const;

  // The stage's parameter struct from --params (validated).
  template <class Params>
  Params load_params() const {
    return params::from_yaml_file<Params>(params_file);
  }
};

// Parses the command line, runs `body`, returns the process exit code.
int run(int argc, char** argv, const Spec& spec, const std::function<void(Context&)>& body);

// Runs `work`; while `resuming` from the checkpoint file `checkpoint`, a bad-input error
// that names no file is the checkpoint's (its state is what the run goes on from), and is
// rethrown naming it.
template <class Work>
auto naming_checkpoint(const std::string& checkpoint, bool resuming, Work&& work) {
  try {
    return work();
  } catch (const Error& e) {
    if (!resuming || e.kind() != ErrorKind::bad_input || !e.context().file.empty()) throw;
    ErrorContext c = e.context();
    c.file = checkpoint;
    throw Error::input(e.message(), c);
  }
}

}  // namespace gsr::stage
