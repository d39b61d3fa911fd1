// A grain-by-grain pile whose buried grains are held at rest, so that the cost of a step
// follows the grains that move, not the size of the pile.
//
// The pile is kept whole here (every disc's state and every pair's contact history); the
// engine simulates only part of it: the bottom line, the *active* grains (not held) and
// the *boundary*: held grains within reach of an active one, as fixed discs. A grain is
// held when it is at rest and lies deep below the local free surface, or, with an active
// region (HoldParams::active_region), far from where the next grain is placed; its
// velocity and higher derivatives are then set to zero. It stays held until the end, or,
// with HoldParams::release_force_change, until the load on it changes: the weight of the
// grains placed later reaches it through its contacts with moving grains, and it is set
// free to follow that load (checked at every placement); with an active region, also when
// a grain is placed within the region's half-width of it while it lies above the hold depth.
// Held grains away from the boundary are not in the engine at all; their contacts with
// each other keep their springs, untouched. release() gives the whole pile with every
// grain mobile again, to be relaxed by equilibrate like any deposit.
//
//   HeldPile pile(first_engine_state, hold, model, d_max);
//   pile.add_disc(r, place);      // places the new grain, holds what is at rest outside its reach
//   pile.engine().run(steps);     // the active part only
//   EngineSnapshot all = pile.release();
//
// Between add_disc and the next run the pile is wholly in state(); HeldPile(state(), ...)
// goes on from there bit for bit (the checkpoints of a long deposition).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/workflow.hpp"
#include "dem/engine.hpp"
#include "prep/placement.hpp"

namespace gsr::prep {

// What a HeldPile holds between two runs of its engine: the engine is built from it.
struct HeldPileState {
  dem::EngineSnapshot pile;                       // every disc, every pair (contact history)
  std::vector<std::uint8_t> held;                 // per disc
  std::array<std::vector<double>, 3> held_force;  // per disc: the load it was held under (fx, fy, torque / R)
  std::uint64_t releases = 0, wakes = 0;
};

class HeldPile {
 public:
  HeldPile(const dem::EngineSnapshot& start, const HoldParams& hold, const dem::EngineParams& model, double d_max);
  // Goes on from a state() (the same hold, model and d_max).
  HeldPile(HeldPileState state, const HoldParams& hold, const dem::EngineParams& model, double d_max);

  // The whole pile as add_disc or refresh_boundary left it; Error::internal once the engine has run since.
  HeldPileState state() const;

  dem::Engine& engine() { return *engine_; }
  const dem::Engine& engine() const { return *engine_; }

  // Takes the engine's state into the pile, holds the grains now deep and at rest, and
  // restarts the engine on the new active part with one more grain, at rest where
  // `place` puts it on the whole pile.
  void add_disc(double r, const std::function<Spot(const PileView&)>& place);

  // Takes the engine's state into the pile and restarts the engine with the boundary of
  // the active grains where they are now (between runs of one wait: an active grain that
  // travels farther than the boundary's reach would otherwise pass into held grains).
  void refresh_boundary();
  // Some active grain has moved more than half the boundary's reach since the engine started.
  bool boundary_outrun() const;

  // The whole pile, every grain mobile (held ones at rest), in placement order; the last
  // call (the engine is not restarted).
  dem::EngineSnapshot release();

  std::size_t held_count() const;
  std::uint64_t releases() const { return releases_; }  // held grains set free by a load change
  std::uint64_t wakes() const { return wakes_; }  // held grains set free by a grain placed near them
  std::size_t engine_size() const { return ids_.size(); }

 private:
  void take_engine_state();      // engine -> pile_
  std::vector<std::uint8_t> deep_grains() const;  // per disc: below the hold depth
  bool outside_active_region(std::size_t g, double spot_x) const;  // false without an active region
  // Holds the grains at rest that are deep or outside the active region around spot_x:
  // marks held_, zeroes their derivatives; returns the new ones.
  std::vector<std::uint32_t> hold_resting_grains(const std::vector<std::uint8_t>& deep, double spot_x);
  void net_forces();             // force_ <- contact forces + weight of every disc of pile_
  // Records the force the newly held grains are held under and frees the other held
  // grains whose force has changed beyond HoldParams::release_force_change; true when it
  // computed force_ (the release is on).
  bool release_reloaded_grains(const std::vector<std::uint32_t>& newly_held);
  // Frees the held grains above the hold depth within the active region around spot_x, and
  // those touching nothing.
  void wake_landing_site(const std::vector<std::uint8_t>& deep, double spot_x, bool forces_current);
  void set_free(std::size_t g);  // from rest under force_
  double disc_mass(std::size_t g) const;
  void start_engine();           // pile_ -> engine_ over bottom + boundary + active

  HoldParams hold_;
  dem::EngineParams model_;
  double d_max_;
  dem::EngineSnapshot pile_;            // every disc, every pair (contact history)
  std::vector<std::uint8_t> held_;      // per disc of pile_
  std::vector<std::uint32_t> ids_;      // engine index -> pile_ index (ascending)
  std::array<std::vector<double>, 3> force_;       // fx, fy, torque / R of every disc
  std::array<std::vector<double>, 3> held_force_;  // the same when the disc was held
  std::uint64_t releases_ = 0;
  std::uint64_t wakes_ = 0;
  std::unique_ptr<dem::Engine> engine_;
};

}  // namespace gsr::prep
