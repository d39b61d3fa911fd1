// The two-disc collision run by the project's DEM engine (dem::Engine: two mobile discs,
// no gravity, a periodic box wide enough that they only meet once), sampled like the
// CVODE reference so that the two can be compared sample by sample.
#pragma once

#include <cstdint>
#include <vector>

#include "crosscheck/two_disc_cvode.hpp"
#include "dem/integrator.hpp"

namespace gsr::crosscheck {

struct EngineTrajectory {
  std::vector<TrajectorySample> samples;  // one per requested time
  std::uint64_t steps = 0;
  std::uint64_t force_evaluations = 0;  // one per step, plus the start-up ones
};

// times: multiples of dt (to 1e-9 relative), non-decreasing. The initial x of both discs
// must lie in [0, width); the engine wraps positions into the box at neighbour-list
// rebuilds, so a run whose discs leave it is refused when sampled. Throws gsr::Error::input.
EngineTrajectory run_engine(const TwoDiscSetup& setup, const std::vector<double>& times,
                            double dt, double width, dem::Scheme scheme = dem::Scheme::gear4);

}  // namespace gsr::crosscheck
