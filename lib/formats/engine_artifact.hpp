// The engine's full dynamical state in an artifact, so that a restarted run continues
// bit for bit: all Gear derivatives, forces of the last evaluation, external loads, the
// candidate pairs with their contact history (tangential spring, touching and sliding
// flags), the neighbour-list reference positions, the counters and the step number.
// A random stream's state (e.g. of the grain-by-grain deposition) is saved beside it.
#pragma once

#include <string>

#include "artifact/reader.hpp"
#include "artifact/writer.hpp"
#include "core/rng.hpp"
#include "dem/engine.hpp"

namespace gsr::dem {

// Datasets under "<group>/" (default "engine/").
void write_snapshot(artifact::ArtifactWriter& out, const EngineSnapshot& snapshot,
                    const std::string& group = "engine");
// Reads them back; inconsistent sizes are a bad-input error naming the dataset.
EngineSnapshot read_snapshot(const artifact::ArtifactReader& in, const std::string& group = "engine");

// The engine parameters (contact law, density, gravity, dt, scheme, skin) under
// "<group>/" (default "model/"), one dataset each with its units, so a later stage runs
// exactly the same model.
void write_engine_params(artifact::ArtifactWriter& out, const EngineParams& params,
                         const std::string& group = "model");
EngineParams read_engine_params(const artifact::ArtifactReader& in, const std::string& group = "model");

// The engine of a deposit or packing artifact (its snapshot and model). The engine's own
// checks of the snapshot against the model -- a pair index out of range, a fixed disc that
// moves, a time step above the stability limit, a period too narrow -- are bad input that
// names the file; every consumer of those kinds builds (or first checks) its engine here.
Engine read_engine(const artifact::ArtifactReader& in);

void write_random_stream(artifact::ArtifactWriter& out, const std::string& name, const RandomStream& rng);
RandomStream read_random_stream(const artifact::ArtifactReader& in, const std::string& name);

}  // namespace gsr::dem
