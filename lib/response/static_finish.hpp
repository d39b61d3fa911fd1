// The end of a dynamic relaxation by a static solve: once a settling packing's contact
// network has stopped changing, Newton iterations on that network (static_network.hpp)
// remove what is left of the out-of-balance forces, and the packing is put at rest in the
// static state -- instead of integrating every grain through the slow tail of the approach
// to rest. The dynamics then goes on, so that the five equilibrium tests judge the result
// as they judge a dynamic relaxation. Half the relaxation's cost, but the packings it
// leaves slide more under a load than those of the dynamics (the tail moves contacts away
// from the Coulomb cap), so no workflow uses it (docs/fast-model.md).
#pragma once

#include <string>

#include "dem/engine.hpp"
#include "response/static_network.hpp"

namespace gsr::response {

struct StaticFinish {
  bool applied = false;
  PolishResult polish;
  std::size_t drawn_inside_cap = 0;  // springs at the Coulomb cap drawn just inside it
  std::string why_not;  // when not applied: what the solve found
};

// Solves the engine's touching network for static equilibrium under gravity and the
// engine's external forces, to tolerance_over_weight of the mean grain weight, letting
// contacts close and open as polish_snapshot does. Applied (the engine replaced by one at
// rest in the solved state) only if Newton converged on an intact network, the springs it
// leaves on the Coulomb cap found a sticking equilibrium just inside it, and no grain moved
// by half the neighbour-list skin; otherwise the engine is left as it was.
StaticFinish finish_statically(dem::Engine& engine, double tolerance_over_weight);

}  // namespace gsr::response
