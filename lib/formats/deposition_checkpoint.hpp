// A grain-by-grain deposition's checkpoint (gsr.deposition-checkpoint): where the
// deposition stood just after a grain was placed (prep::DepositionState), so that prepare
// goes on from there after an interruption and ends in the bits of a run never interrupted.
// The pile's engine state is under "engine/" as in a deposit; the held pile's flags and
// loads under "held/"; the spot stream under "deposition/positions"; the counters are
// attributes. docs/artifacts.md.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

#include "artifact/reader.hpp"
#include "artifact/writer.hpp"
#include "formats/checkpoint_file.hpp"
#include "prep/grain_by_grain.hpp"

namespace gsr::prep {

void write_deposition_state(artifact::ArtifactWriter& out, const DepositionState& state);
// Reads it back; sizes that disagree with the pile's are a bad-input error naming the dataset.
DepositionState read_deposition_state(const artifact::ArtifactReader& in);

// The checkpoint file of one prepare run (formats/checkpoint_file.hpp): this run's
// parameters, sample and program version, or it is not used.
//
//   DepositionCheckpointFile file(path, params, sample, seed, std::chrono::seconds(600));
//   log(file.note());
//   protocol.run(params, sample, progress, file.checkpoints());
//   ... write the deposit ...;  file.remove();
class DepositionCheckpointFile : public formats::StateCheckpointFile<DepositionState, DepositionCheckpoints> {
 public:
  DepositionCheckpointFile(std::filesystem::path path, const PrepareParams& params, std::int64_t sample,
                           std::uint64_t seed, std::chrono::steady_clock::duration interval);
};

}  // namespace gsr::prep
