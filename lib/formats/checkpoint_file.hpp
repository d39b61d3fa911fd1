// The file a long stage keeps its checkpoint in (prepare's deposition, equilibrate's
// relaxation): read when it exists, written again (to a temporary name, then renamed) when
// `interval` of wall time has passed since the last save, removed once the stage's artifact
// is written. A checkpoint is this run's when its parameters, its program version and each
// identity attribute (the sample, the input) are this run's; another run's is not used (its
// bits would not be this run's) and is replaced at the first save. A file that is not a
// sound checkpoint of the kind is bad input (exit 2), left as it is.
//
//   CheckpointFile file(path, kind, provenance, {{"sample", sample, ""}}, interval, "starts from its first grain");
//   log(file.note());
//   if (file.found()) ... read the state from *file.found() ...
//   if (file.due()) file.save([&](ArtifactWriter& out) { ... the state ... });
//   ... write the stage's artifact ...;  file.remove();
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "artifact/reader.hpp"
#include "artifact/writer.hpp"

namespace gsr::formats {

class CheckpointFile {
 public:
  // A root attribute the checkpoint must carry with this value; `other` names another value
  // in the log ("another deposit"; empty: the attribute's name and the value found).
  struct Identity {
    std::string attribute;
    artifact::AttributeValue value;
    std::string other;
  };

  // `start`: what the stage does without a checkpoint, for the note ("the deposition starts
  // from its first grain").
  CheckpointFile(std::filesystem::path path, artifact::ArtifactType kind, artifact::Provenance provenance,
                 std::vector<Identity> identity, std::chrono::steady_clock::duration interval, const std::string& start);

  const std::optional<artifact::ArtifactReader>& found() const { return found_; }  // this run's checkpoint
  const std::string& note() const { return note_; }                                // what was found at the path
  const std::filesystem::path& path() const { return path_; }
  bool due() const { return std::chrono::steady_clock::now() - last_ >= interval_; }
  // Writes the identity attributes and `contents`, then commits.
  void save(const std::function<void(artifact::ArtifactWriter&)>& contents);
  void remove() const;  // the file, and its temporary if a save was cut short

 private:
  std::filesystem::path path_;
  artifact::ArtifactType kind_;
  artifact::Provenance provenance_;
  std::vector<Identity> identity_;
  std::chrono::steady_clock::duration interval_;
  std::chrono::steady_clock::time_point last_;
  std::optional<artifact::ArtifactReader> found_;
  std::string note_;
};

// A stage's checkpoints of one kind of state (prep::DepositionState with its
// DepositionCheckpoints, equilibrium::RelaxState with its RelaxCheckpoints): the file, the
// state found in it, and the hooks the stage's loop calls.
template <class State, class Hooks>
class StateCheckpointFile {
 public:
  using Read = std::function<State(const artifact::ArtifactReader&)>;  // reads, and checks against the run
  using Write = void (*)(artifact::ArtifactWriter&, const State&);
  using Describe = std::string (*)(const State&);  // for the note: where the state stands

  StateCheckpointFile(CheckpointFile file, const Read& read, Write write, Describe describe)
      : file_(std::move(file)), write_(write), note_(file_.note()) {
    if (!file_.found()) return;
    found_ = read(*file_.found());
    note_ += ": " + describe(*found_);
  }

  const std::string& note() const { return note_; }  // what was found at the path
  bool resumes() const { return found_.has_value(); }
  // Valid while this object lives.
  Hooks checkpoints() {
    return {.resume_from = found_ ? &*found_ : nullptr,
            .due = [this] { return file_.due(); },
            .save = [this](const State& state) {
              file_.save([&](artifact::ArtifactWriter& out) { write_(out, state); });
            }};
  }
  void remove() const { file_.remove(); }

 private:
  CheckpointFile file_;
  Write write_;
  std::optional<State> found_;
  std::string note_;
};

}  // namespace gsr::formats
