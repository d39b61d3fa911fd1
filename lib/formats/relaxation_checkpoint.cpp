#include "formats/relaxation_checkpoint.hpp"

#include "artifact/types.hpp"
#include "core/error.hpp"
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

// What a relaxation never changes is the deposit's: its discs and their sizes, the fixed
// ones and their heights, the period, the step and the scheme.
RelaxState read_for(const artifact::ArtifactReader& in, const artifact::ArtifactReader& deposit) {
  RelaxState s = read_relax_state(in);
  const dem::EngineSnapshot& e = s.engine;
  const dem::EngineSnapshot d = dem::read_snapshot(deposit);
  const auto refuse = [&](const std::string& dataset, const std::string& what) {
    throw Error::input("a relaxation state this deposit cannot have led to: " + what,
                       {.file = in.path().string(), .key = "dataset '" + dataset + "'",
                        .expected = "that of " + deposit.path().string()});
  };
  if (e.radius != d.radius) refuse("engine/radius", "other discs");
  if (e.fixed != d.fixed) refuse("engine/fixed", "other fixed discs");
  if (e.dt != d.dt || e.width != d.width) refuse("engine/scalars", "another time step or period");
  if (e.scheme != d.scheme) refuse("engine/scheme", "another scheme");
  for (std::size_t i = 0; i < e.radius.size(); ++i)  // (x may have been wrapped into the period)
    if (e.fixed[i] && e.y[0][i] != d.y[0][i]) refuse("engine/y", "a fixed disc moved (disc " + std::to_string(i) + ")");
  return s;
}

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
                          [&](const artifact::ArtifactReader& in) { return read_for(in, deposit); }, write_relax_state,
                          where) {}

}  // namespace gsr::equilibrium
