// A relaxation's checkpoint (gsr.relaxation-checkpoint): where equilibrate's relaxation
// stood just after a check (equilibrium::RelaxState), so that an interrupted equilibrate
// goes on from there and ends in the bits of a run never interrupted. The engine state is
// under "engine/" as in a packing, the counters are attributes, and the deposit it relaxes
// is named by its content (`deposit_content_sha256`). docs/artifacts.md.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

#include "artifact/reader.hpp"
#include "artifact/writer.hpp"
#include "equilibrium/relax.hpp"
#include "formats/checkpoint_file.hpp"

namespace gsr::equilibrium {

void write_relax_state(artifact::ArtifactWriter& out, const RelaxState& state);
RelaxState read_relax_state(const artifact::ArtifactReader& in);

// The checkpoint file of one equilibrate run (formats/checkpoint_file.hpp): this run's
// parameters, deposit (by content) and program version, or it is not used.
class RelaxationCheckpointFile : public formats::StateCheckpointFile<RelaxState, RelaxCheckpoints> {
 public:
  RelaxationCheckpointFile(std::filesystem::path path, const std::string& parameters,
                           const artifact::ArtifactReader& deposit, std::chrono::steady_clock::duration interval);
};

}  // namespace gsr::equilibrium
