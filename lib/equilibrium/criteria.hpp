// The five equilibrium tests of Atman et al. 2005, applied after every period of
// check_every_steps steps. Each reads an EquilibriumSample (a plain record of what one
// check observed) and never changes anything; all five must hold.
//   (1) no contact gained or lost during the period
//   (2) no sliding contact
//   (3) the force on the bottom equals the load (the weight of all grains, plus any
//       applied external force) within a relative tolerance
//   (4) every mobile grain has at least min_contacts contacts
//   (5) the kinetic energy per grain is below a threshold
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "core/workflow.hpp"
#include "dem/engine.hpp"

namespace gsr::equilibrium {

struct EquilibriumSample {
  std::uint64_t contacts_made = 0;    // during the period
  std::uint64_t contacts_broken = 0;  // during the period
  std::uint64_t sliding = 0;          // sliding contacts now
  double bottom_force_x = 0.0;        // total force the grains exert on the fixed bottom
  double bottom_force_y = 0.0;        //   (pushed down: negative y)
  double load_x = 0.0;                // what the bottom must carry: weight + external forces
  double load_y = 0.0;                //   (negative y for a downward load)
  std::uint64_t grains = 0;           // mobile grains
  std::uint64_t grains_below_min = 0; // mobile grains with fewer than min_contacts contacts
  std::uint32_t min_contacts = 0;     // the smallest contact count of a mobile grain
  double kinetic_energy_per_grain = 0.0;
};

struct Thresholds {
  double weight_tolerance = 1e-4;      // relative, on |bottom force + load| / |load|
  std::uint32_t min_contacts = 2;
  double kinetic_energy_per_grain = 0.0;  // absolute (energy units)
};

// Thresholds in absolute units for a packing: the workflow gives the kinetic energy in
// units of <m> g <d> (mean mass, gravity, mean diameter of the mobile grains).
Thresholds thresholds_for(const EquilibriumParams& params, const dem::Engine& engine);

struct CriterionResult {
  bool holds = false;
  std::string detail;  // "(3) bottom force off by 2.1e-3 (tolerance 1e-4)"
};

CriterionResult no_contact_changes(const EquilibriumSample& s);
CriterionResult no_sliding(const EquilibriumSample& s);
CriterionResult bottom_carries_load(const EquilibriumSample& s, const Thresholds& t);
CriterionResult enough_contacts(const EquilibriumSample& s, const Thresholds& t);
CriterionResult at_rest(const EquilibriumSample& s, const Thresholds& t);

// All five, in the paper's order.
std::array<CriterionResult, 5> evaluate(const EquilibriumSample& s, const Thresholds& t);
bool all_hold(const std::array<CriterionResult, 5>& results);
// "failing: (1) 3 contacts made, 1 broken; (5) KE/grain 2.3e-6 > 1e-8" or "all hold".
std::string summary(const std::array<CriterionResult, 5>& results);

// What a check sees in `engine` now; the contact changes of the period are passed in
// (the caller takes them from the engine once per period).
EquilibriumSample observe(const dem::Engine& engine, const dem::ContactChanges& period_changes,
                          std::uint32_t min_contacts);

}  // namespace gsr::equilibrium
