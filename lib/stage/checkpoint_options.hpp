#pragma once
// The --checkpoint FILE and --checkpoint-seconds S options of a stage whose work is long
// (prepare's deposition, equilibrate's relaxation): where the state is saved, and the
// wall-clock time between two saves.
#include <chrono>
#include <string>

#include "stage/scaffold.hpp"

namespace gsr::stage {

struct CheckpointOptions {
  std::string file;        // empty: no checkpoint
  double seconds = 600.0;  // between two saves

  // Adds both options; `file_help` says what --checkpoint saves and when it is removed,
  // `zero_means` when a save follows at --checkpoint-seconds 0 ("after every check").
  void add_to(po::options_description& options, const std::string& file_help, const std::string& zero_means);
  // The time between two saves; bad input (exit 2) for a number of seconds out of range.
  std::chrono::steady_clock::duration interval() const;

 private:
  std::string zero_means_;
};

}  // namespace gsr::stage
