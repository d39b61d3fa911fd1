#include "formats/relaxation_checkpoint.hpp"

#include "artifact/types.hpp"
#include "formats/engine_artifact.hpp"

namespace gsr::equilibrium {

void write_relax_state(artifact::ArtifactWriter& out, const RelaxState& s) {
  out.attribute("relaxation_steps", s.steps);
  out.attribute("checks", s.checks);
  out.attribute("finish_attempts", s.finish_attempts);
  out.attribute("last_finish_attempt", s.last_attempt);
  out.attribute("trial_steps", s.trial_steps);
  dem::write_snapshot(out, s.engine);
}

RelaxState read_relax_state(const artifact::ArtifactReader& in) {
  RelaxState s;
  s.steps = in.unsigned_integer("relaxation_steps");
  s.checks = in.unsigned_integer("checks");
  s.finish_attempts = in.unsigned_integer("finish_attempts");
  s.last_attempt = in.unsigned_integer("last_finish_attempt");
  s.trial_steps = in.unsigned_integer("trial_steps");
  s.engine = dem::read_snapshot(in);
  return s;
}

namespace {

std::string where(const RelaxState& s) { return std::to_string(s.steps) + " steps relaxed"; }

}  // namespace

RelaxationCheckpointFile::RelaxationCheckpointFile(std::filesystem::path path, const std::string& parameters,
                                                   const artifact::ArtifactReader& deposit,
                                                   std::chrono::steady_clock::duration interval)
    : StateCheckpointFile(formats::CheckpointFile(std::move(path), artifact::kRelaxationCheckpointType,
                                                  {.stage = "equilibrate", .parameters = parameters,
                                                   .seed = deposit.unsigned_integer("seed")},
                                                  {{"deposit_content_sha256", deposit.content_sha256(),
                                                    "another deposit"}},
                                                  interval, "the relaxation starts from the deposit"),
                          read_relax_state, write_relax_state, where) {}

}  // namespace gsr::equilibrium
