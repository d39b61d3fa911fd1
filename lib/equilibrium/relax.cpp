#include "equilibrium/relax.hpp"

namespace gsr::equilibrium {

RelaxResult relax(dem::Engine& engine, std::uint64_t check_every, std::uint64_t max_steps,
                  const Thresholds& thresholds,
                  const std::function<void(std::uint64_t, const std::string&)>& progress) {
  RelaxResult result;
  engine.take_contact_changes();  // the first period starts now
  while (result.steps < max_steps) {
    engine.run(static_cast<std::size_t>(check_every));
    result.steps += check_every;
    ++result.checks;
    const dem::ContactChanges changes = engine.take_contact_changes();
    result.last = evaluate(observe(engine, changes, thresholds.min_contacts), thresholds);
    if (all_hold(result.last)) {
      result.reached = true;
      break;
    }
    if (progress) progress(result.steps, summary(result.last));
  }
  return result;
}

}  // namespace gsr::equilibrium
