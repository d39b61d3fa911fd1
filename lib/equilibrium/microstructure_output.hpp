// The microstructure of an equilibrated packing (analysis/microstructure.hpp) computed
// from the engine's state and written into the packing artifact under "microstructure/".
// This adapter keeps analysis/ free of engine internals.
#pragma once

#include <string>

#include "analysis/microstructure.hpp"
#include "artifact/writer.hpp"
#include "dem/engine.hpp"

namespace gsr::equilibrium {

// Discs and touching contacts (with their forces) of the engine's current state.
analysis::PackingView packing_view(const dem::Engine& engine);

// Writes layer geometry, solid fraction, contact numbers, 5-degree angle histograms and
// the fabric; returns a one-line summary ("phi_bulk 0.819, Z 3.38, h 42.1, a4 0.05").
std::string write_microstructure(artifact::ArtifactWriter& out, const dem::Engine& engine);

}  // namespace gsr::equilibrium
