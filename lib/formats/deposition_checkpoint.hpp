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
#include "prep/grain_by_grain.hpp"

namespace gsr::prep {

void write_deposition_state(artifact::ArtifactWriter& out, const DepositionState& state);
// Reads it back; sizes that disagree with the pile's are a bad-input error naming the dataset.
DepositionState read_deposition_state(const artifact::ArtifactReader& in);

// The checkpoint file of one prepare run: read when it exists, written again (to a
// temporary name, then renamed) at the first grain placed after every `interval` of wall
// time, removed once the deposit is written.
//
//   DepositionCheckpointFile file(path, params, sample, seed, std::chrono::seconds(600));
//   log(file.note());
//   protocol.run(params, sample, progress, file.checkpoints());
//   ... write the deposit ...;  file.remove();
//
// A checkpoint of other parameters, another sample or another program version is not used
// (its bits would not be this run's); it is replaced at the first save. A file that is not
// a sound checkpoint is bad input (exit 2), left as it is.
class DepositionCheckpointFile {
 public:
  DepositionCheckpointFile(std::filesystem::path path, const PrepareParams& params, std::int64_t sample,
                           std::uint64_t seed, std::chrono::steady_clock::duration interval);

  const std::string& note() const { return note_; }  // what was found at the path
  bool resumes() const { return found_.has_value(); }
  // Valid while this object lives.
  DepositionCheckpoints checkpoints();
  void remove() const;

 private:
  void save(const DepositionState& state);

  std::filesystem::path path_;
  std::string parameters_;  // canonical text
  std::string preparation_;
  std::int64_t sample_;
  std::uint64_t seed_;
  std::chrono::steady_clock::duration interval_;
  std::chrono::steady_clock::time_point last_;
  std::optional<DepositionState> found_;
  std::string note_;
};

}  // namespace gsr::prep
