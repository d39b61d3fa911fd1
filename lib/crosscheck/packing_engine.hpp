// The packing overload of packing_model.hpp run by the project's engine (dem::Engine) at a
// chosen time step and scheme, sampled like the CVODE reference (PackingSample) so that
// the two can be compared sample by sample.
#pragma once

#include <cstdint>
#include <vector>

#include "crosscheck/packing_model.hpp"
#include "dem/integrator.hpp"

namespace gsr::crosscheck {

struct PackingEngineRun {
  std::vector<PackingSample> samples;  // one per requested time
  std::uint64_t steps = 0;
  std::uint64_t force_evaluations = 0;  // one per step (a restored snapshot needs no start-up)
  double cpu_seconds = 0.0;             // of the stepping only
  // What the model's regime forbids, as the engine saw it (each should stay 0).
  std::uint64_t contacts_made = 0, contacts_broken = 0;
  std::uint64_t sliding_contact_steps = 0;  // sum over steps of the sliding contacts
  std::uint64_t sliding_at_start = 0;        // sliding contacts of the snapshot
};

// Smallest-pair contact time pi sqrt(m_eff,min / k_n) of the snapshot's discs (the two
// lightest mobile discs), the unit of dt = t_c / n.
double contact_time(const dem::EngineSnapshot& snapshot, const dem::EngineParams& params);

// Runs the engine from `snapshot` (its Gear derivatives rescaled exactly to dt; for velocity
// Verlet q3 = 0) with the load of `model` applied as F(t_k) = F0 min(t_k / T, 1) for the
// step that ends at t_k = k dt: the engine evaluates the forces of that step at the
// predicted state at t_k (both schemes), so the load is the continuous ramp sampled where
// the forces are evaluated. times: multiples of dt (to 1e-9 relative), non-decreasing.
// `spring`: the engine's tangential spring update (the model's law, whatever it is, is
// the continuous-time one). Throws gsr::Error::input (times, or a dt above the stability
// limit).
PackingEngineRun run_packing_engine(const PackingModel& model, const dem::EngineSnapshot& snapshot, double dt,
                                    dem::Scheme scheme, const std::vector<double>& times,
                                    dem::TangentialSpring spring = dem::TangentialSpring::rectangle);

}  // namespace gsr::crosscheck
