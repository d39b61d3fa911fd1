// Runs an engine until the five equilibrium tests hold at a check, or a step budget is
// spent (which is a failure the caller reports, with the tests that still fail).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "equilibrium/criteria.hpp"

namespace gsr::equilibrium {

struct RelaxResult {
  bool reached = false;
  std::uint64_t steps = 0;  // steps run here
  std::uint64_t checks = 0;
  std::array<CriterionResult, 5> last{};
};

// progress(steps run so far, summary of the last check).
RelaxResult relax(dem::Engine& engine, std::uint64_t check_every, std::uint64_t max_steps,
                  const Thresholds& thresholds,
                  const std::function<void(std::uint64_t, const std::string&)>& progress = {});

}  // namespace gsr::equilibrium
