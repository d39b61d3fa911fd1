// Runs an engine until the five equilibrium tests hold at a check, or a step budget is
// spent (which is a failure the caller reports, with the tests that still fail).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "dem/engine.hpp"
#include "equilibrium/criteria.hpp"

namespace gsr::equilibrium {

struct RelaxResult {
  bool reached = false;
  std::uint64_t steps = 0;  // steps run here
  std::uint64_t checks = 0;
  std::array<CriterionResult, 5> last{};
  std::uint64_t finish_attempts = 0;
  std::uint64_t finishes_applied = 0;  // 1 if the relaxation ended by a finish, else 0
  std::uint64_t trial_steps = 0;       // run after finishes that were then discarded (not in steps)
};

// An attempt to end the relaxation otherwise than by dynamics (response/static_finish.hpp):
// made after a check that finds no contact made or broken in its period, every grain with
// enough contacts and the kinetic energy below kinetic_energy_per_grain, at most once per
// retry_after_steps; attempt returns whether it changed the engine. A changed engine is
// run one period and kept if the five tests then hold (the relaxation ends there);
// otherwise the relaxation goes on from the state before the attempt, as if none was made.
struct Finisher {
  double kinetic_energy_per_grain = 0.0;
  std::uint64_t retry_after_steps = 0;
  std::function<bool(dem::Engine&)> attempt;
};

// Where a relaxation stands just after a check that did not end it: enough to go on from
// there bit for bit.
struct RelaxState {
  dem::EngineSnapshot engine;
  std::uint64_t steps = 0, checks = 0;
  std::uint64_t finish_attempts = 0, last_attempt = 0, trial_steps = 0;  // the static finish's
};

// A long relaxation's checkpoints: after each check that does not end it, `due()` says
// whether to hand the state to `save`; `resume_from` is a saved state of the same engine
// parameters, thresholds and finisher, from which relax goes on (replacing the engine's state).
struct RelaxCheckpoints {
  const RelaxState* resume_from = nullptr;
  std::function<bool()> due;
  std::function<void(const RelaxState&)> save;
};

// progress(steps run so far, summary of the last check). A relaxation resumed from a
// checkpoint ends in the same bits as one never interrupted.
RelaxResult relax(dem::Engine& engine, std::uint64_t check_every, std::uint64_t max_steps,
                  const Thresholds& thresholds,
                  const std::function<void(std::uint64_t, const std::string&)>& progress = {},
                  const Finisher* finisher = nullptr, const RelaxCheckpoints& checkpoints = {});

}  // namespace gsr::equilibrium
