// The elastic stiffness of a packing measured on its contact network, with nothing fitted:
// a homogeneous strain is imposed on the bulk through clamped layers above and below it,
// the grains between relax to static equilibrium on the network (the static solve of the
// responses, contact law and Coulomb cap included), and the change of the Love-Weber stress
// of the middle of the slab divided by the strain gives the plane-strain stiffnesses.
//
//   strain xx:  the box width and every grain's x grow by (1 + e), periodic images with them
//   strain zz:  every grain's height (from the mid-plane) grows by (1 + e)
//   shear:      every grain moves by g (y - y_mid) along x (engineering shear g)
// Each strain is applied with both signs and the difference taken (central difference), so
// the residual forces of the reference and the second-order terms cancel. Tangential
// springs take the affine change of their contact's tangential separation.
// Stresses are tension-positive; C11 = dsxx/exx, C31 = dszz/exx, C13 = dsxx/ezz,
// C33 = dszz/ezz, C55 = dsxz/g. In the frame of docs/elastic-theory.md (x horizontal,
// z vertical) C13 and C31 agree for an elastic network: their difference is a check.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "dem/engine.hpp"

namespace gsr::response {

struct StiffnessOptions {
  double strain = 1e-8;           // of each applied deformation (contacts a hair deep must not open)
  double clamp_over_d = 3.0;      // thickness of each clamped layer, in mean diameters
  double margin_over_d = 2.0;     // stress measured this far inside the free slab
  double polish_tolerance_over_weight = 1e-10;
};

struct NetworkStiffness {
  double c11 = 0, c13 = 0, c31 = 0, c33 = 0, c55 = 0;  // force / length (2D)
  std::size_t free_grains = 0, measured_contacts = 0;
  double measured_area = 0;
  int max_iterations = 0;          // of the polishes
  bool converged = true;           // every polish reached its tolerance
  std::size_t max_at_coulomb = 0;  // network contacts at the Coulomb cap (sliding), largest of the polishes
  std::size_t max_opened = 0;      // network contacts opened by a strain, largest of the polishes
};

// The packing must be in static equilibrium (equilibrate's output); it is polished first.
NetworkStiffness network_stiffness(const dem::EngineSnapshot& packing, const dem::EngineParams& model,
                                   const StiffnessOptions& options = {});

// The same for the lower or the upper half of the layer alone (grain centres below or
// above the middle of the mobile grains' centres), the other half held fixed: whether the
// stiffness varies with depth.
NetworkStiffness network_stiffness_of_half(const dem::EngineSnapshot& packing, const dem::EngineParams& model,
                                           bool upper, const StiffnessOptions& options = {});

// The stiffness in height bands, with the clamps away from them: the whole slab is strained
// as above (clamped layers at the top and the bottom), and each band's constants come from
// its own stress (the Love-Weber stress of the contacts whose midpoint lies in it) against
// its own strain (the affine fit of its free grains' displacements), C = S E^-1 over the
// three strains; so a soft band that strains more than the imposed strain is not taken for a
// stiff one. The bands divide the measured slab (inside the margins) into equal heights.
struct BandStiffness {
  double y_lo = 0, y_hi = 0;                           // the band, in the packing's heights
  double c11 = 0, c13 = 0, c31 = 0, c33 = 0, c55 = 0;  // force / length (2D)
  double zz_strain = 0;  // the band's vertical strain per imposed vertical strain
  std::size_t grains = 0, contacts = 0;
};
struct StiffnessProfile {
  std::vector<BandStiffness> bands;
  double y_bottom = 0, y_top = 0;  // the mobile grains' extent, the bands' frame
  bool converged = true;
  std::size_t max_at_coulomb = 0, max_opened = 0;
};
StiffnessProfile network_stiffness_profile(const dem::EngineSnapshot& packing, const dem::EngineParams& model,
                                           int bands, const StiffnessOptions& options = {});

// One measurement of network-stiffness; a part too thin for the clamps is not measured,
// and why is kept (the table says it).
struct MeasuredPart {
  bool measured = false;
  std::string not_measured;  // the reason, when not measured
  NetworkStiffness stiffness;
};

// What network-stiffness measures on one packing: with bands = 0 the whole layer and then
// each half of it (the halves only if the whole was measured), else the stiffness profile
// in `bands` height bands. P is the mobile grains' weight per unit width, the unit of the
// stiffnesses in the tables.
struct PackingStiffness {
  double pressure = 0;
  int bands = 0;
  StiffnessOptions options;
  MeasuredPart whole, lower_half, upper_half;  // bands = 0
  StiffnessProfile profile;                    // bands > 0
};
PackingStiffness measure_packing_stiffness(const dem::EngineSnapshot& packing, const dem::EngineParams& model,
                                           int bands, const StiffnessOptions& options = {});

}  // namespace gsr::response
