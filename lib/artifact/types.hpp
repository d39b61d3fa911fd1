// The artifact formats of the pipeline, by name and version: the one place their names
// are written. docs/artifacts.md describes each; formats/schemas.cpp declares what each holds.
#pragma once

#include "artifact/writer.hpp"

namespace gsr::artifact {

inline const ArtifactType kDepositType{"gsr.deposit", 1};    // prepare: the state before equilibrium
inline const ArtifactType kPackingType{"gsr.packing", 1};    // equilibrate: the packing at rest
inline const ArtifactType kResponseType{"gsr.response", 1};  // overload: one direction's responses
inline const ArtifactType kProfileType{"gsr.profile", 1};    // coarse-grain: the mean bottom stresses
inline const ArtifactType kFitType{"gsr.fit", 1};            // elastic-fit: the elasticity fits
inline const ArtifactType kStiffnessType{"gsr.stiffness", 1};  // network-stiffness: a packing's measured stiffness
inline const ArtifactType kDepositionCheckpointType{"gsr.deposition-checkpoint", 1};  // prepare: a deposition to go on from
inline const ArtifactType kRelaxationCheckpointType{"gsr.relaxation-checkpoint", 1};  // equilibrate: a relaxation to go on from

}  // namespace gsr::artifact
