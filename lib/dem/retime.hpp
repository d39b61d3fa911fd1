// A snapshot re-expressed for another time step or integrator, so that a study (the
// stability map, the speed-vs-accuracy chart) can continue one physical state under other
// numerical settings. The state itself is unchanged: positions, velocities,
// accelerations, springs and contact flags are the same physical quantities. (The damping
// coefficients need no such care: Engine(snapshot, params) recomputes them from params.)
#pragma once

#include "dem/engine.hpp"

namespace gsr::dem {

// The Gear scaled derivatives q_k = h^k x^(k) / k! rescaled to the new h; velocity Verlet
// keeps no third derivative (q_3 = 0).
EngineSnapshot retimed(EngineSnapshot s, double dt, Scheme scheme);

// The discs of a snapshot with their masses and inertias (for pair masses, energies).
ParticleState disc_properties(const EngineSnapshot& s, double density);

}  // namespace gsr::dem
