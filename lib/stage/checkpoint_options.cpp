#include "stage/checkpoint_options.hpp"

#include "core/error.hpp"

namespace gsr::stage {

void CheckpointOptions::add_to(po::options_description& options, const std::string& file_help,
                               const std::string& zero_means) {
  zero_means_ = zero_means;
  options.add_options()("checkpoint", po::value(&file), file_help.c_str())(
      "checkpoint-seconds", po::value(&seconds)->default_value(600.0), "wall-clock seconds between two checkpoints");
}

std::chrono::steady_clock::duration CheckpointOptions::interval() const {
  if (!(seconds >= 0.0 && seconds < 1e9))
    throw Error::input("not a number of seconds", {.key = "--checkpoint-seconds", .value = std::to_string(seconds),
                                                   .expected = "0 or more (0: " + zero_means_ + ")"});
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
}

}  // namespace gsr::stage
