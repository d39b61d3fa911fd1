// A snapshot re-expressed for another time step, integrator or damping, so that a study
// (the stability map, the speed-vs-accuracy chart) can continue one physical state under
// other numerical settings. The state itself is unchanged: positions, velocities,
// accelerations, springs and contact flags are the same physical quantities.
//
// Engine(snapshot, params) does not re-check the time step against the stability limit
// (a checkpoint was checked when it was made), so a retimed snapshot is also how a test
// pushes a run past the limit on purpose.
#pragma once

#include "dem/engine.hpp"

namespace gsr::dem {

// The Gear scaled derivatives q_k = h^k x^(k) / k! rescaled to the new h; velocity Verlet
// keeps no third derivative (q_3 = 0).
EngineSnapshot retimed(EngineSnapshot s, double dt, Scheme scheme);

// Every candidate pair's viscous coefficient recomputed from params (after a change of
// the damping model or ratio); density from params.
void refresh_damping(EngineSnapshot& s, const EngineParams& params);

}  // namespace gsr::dem
