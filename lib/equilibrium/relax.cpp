#include "equilibrium/relax.hpp"

namespace gsr::equilibrium {

RelaxResult relax(dem::Engine& engine, std::uint64_t check_every, std::uint64_t max_steps,
                  const Thresholds& thresholds,
                  const std::function<void(std::uint64_t, const std::string&)>& progress,
                  const Finisher* finisher, const RelaxCheckpoints& checkpoints) {
  RelaxResult result;
  std::uint64_t last_attempt = 0;
  if (const RelaxState* from = checkpoints.resume_from) {
    engine = dem::Engine(from->engine, engine.params());
    result.steps = from->steps;
    result.checks = from->checks;
    result.finish_attempts = from->finish_attempts;
    result.trial_steps = from->trial_steps;
    last_attempt = from->last_attempt;
  }
  engine.take_contact_changes();  // the first period starts now
  while (result.steps < max_steps) {
    engine.run(static_cast<std::size_t>(check_every));
    result.steps += check_every;
    ++result.checks;
    const dem::ContactChanges changes = engine.take_contact_changes();
    const EquilibriumSample sample = observe(engine, changes, thresholds.min_contacts);
    result.last = evaluate(sample, thresholds);
    if (all_hold(result.last)) {
      result.reached = true;
      break;
    }
    const bool settled = finisher && result.last[0].holds && result.last[3].holds &&
                         sample.kinetic_energy_per_grain < finisher->kinetic_energy_per_grain;
    if (settled && (result.finish_attempts == 0 || result.steps >= last_attempt + finisher->retry_after_steps)) {
      last_attempt = result.steps;
      ++result.finish_attempts;
      // The finished state is kept only if the five tests hold one period later; else the
      // relaxation goes on from the state before the attempt, bit for bit as without it.
      const dem::EngineSnapshot before = engine.snapshot();
      if (finisher->attempt(engine)) {
        engine.take_contact_changes();
        engine.run(static_cast<std::size_t>(check_every));
        const auto trial = evaluate(observe(engine, engine.take_contact_changes(), thresholds.min_contacts), thresholds);
        if (all_hold(trial)) {
          ++result.finishes_applied;
          result.steps += check_every;
          ++result.checks;
          result.last = trial;
          result.reached = true;
          break;
        }
        result.trial_steps += check_every;
        engine = dem::Engine(before, engine.params());
      }
    }
    if (progress) progress(result.steps, summary(result.last));
    if (checkpoints.due && checkpoints.due())
      checkpoints.save({engine.snapshot(), result.steps, result.checks, result.finish_attempts, last_attempt,
                        result.trial_steps});
  }
  return result;
}

}  // namespace gsr::equilibrium
