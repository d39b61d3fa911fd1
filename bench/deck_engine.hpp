// The engine set up as the LAMMPS reference deck (bench/lammps/in.rl): its law, its time
// step, skin 0.2; scheme "gear" (default) or "vv_half" (velocity Verlet with the half-step
// velocity, LAMMPS's own scheme). Shared by the benchmark programs.
#pragma once

#include <string>

#include "dem/engine.hpp"
#include "formats/lammps_data.hpp"

namespace gsr::bench {

inline dem::EngineParams deck_engine_params(const dem::Packing& packing, const std::string& scheme = "gear") {
  const dem::DeckParams deck = dem::lammps_deck_params(packing);
  dem::EngineParams e;
  e.contact = deck.contact;
  e.dt = deck.dt;
  e.skin = 0.2;
  if (scheme == "vv_half") {
    e.scheme = dem::Scheme::velocity_verlet;
    e.verlet_velocity = dem::VerletVelocity::half_step;
  }
  return e;
}

}  // namespace gsr::bench
