// Grain-by-grain (GG) deposition (Atman et al. 2005): grains are added one at a time, at
// rest, at a random horizontal position, in contact with a grain already at the outer
// surface; the next grain comes after steps_between_grains steps, and only once every
// grain present has at least one contact.
//
// The deposition is dynamics, and it lives here, in prepare: its artifact (deposit.h5)
// holds the full engine state when the last grain has been placed and touches the pile,
// exactly as for rain-like it holds the state at release. equilibrate then relaxes either
// to the five equilibrium tests. (So the artifact contract is the same for both protocols.)
#pragma once

#include <cstdint>
#include <functional>

#include "core/rng.hpp"
#include "core/workflow.hpp"
#include "dem/engine.hpp"
#include "prep/held_pile.hpp"

namespace gsr::prep {

// Height at which a disc of radius r dropped vertically at x first touches one of the
// discs (xs, ys, radii; periodic in x with `width`): max over discs k within reach of
// y_k + sqrt((r + r_k)^2 - dx^2). It then touches that disc and overlaps none.
double landing_height(const std::vector<double>& xs, const std::vector<double>& ys,
                      const std::vector<double>& radii, double width, double r, double x);
// The same over the discs of an engine.
double landing_height(const dem::Engine& engine, double r, double x);

// Appends to s one more mobile disc at rest at (x, y), its neighbour list to be rebuilt at
// the next step: its q2 is the free-fall acceleration (it touches without overlap, so no
// contact force yet), and the blow-up guard's energy scale grows by its potential energy.
void add_disc_at_rest(dem::EngineSnapshot& s, const dem::EngineParams& params, double r, double x, double y);

// A copy of the engine's state with one more mobile disc at rest at (x, y); the neighbour
// list is rebuilt at the next step. Its q2 is the free-fall acceleration (it touches
// without overlap, so no contact force yet).
dem::Engine with_disc_added(const dem::Engine& engine, const dem::EngineParams& params, double r,
                            double x, double y);

struct GrainByGrainResult {
  dem::EngineSnapshot snapshot;  // state after the last grain touched the pile
  dem::EngineParams params;
  std::uint64_t steps = 0;
  std::uint64_t disc_steps = 0;   // sum over steps of the discs the engine simulated (the cost)
  std::size_t held_at_end = 0;    // grains held when the last grain was placed (grain_by_grain.hold)
  std::uint64_t releases = 0;     // held grains set free by a change of their load before the end
  std::uint64_t wakes = 0;        // held grains set free by a grain placed near them (hold.active_region)
};

// Where a deposition stands just after a grain was placed: enough to go on from there bit
// for bit (the radii, the bottom line and the model are drawn again from the parameters).
struct DepositionState {
  std::int64_t placed = 0;          // grains placed so far
  std::uint64_t disc_steps = 0;     // the cost so far (GrainByGrainResult::disc_steps)
  RandomStream::State positions{};  // the stream that draws the grains' spots
  HeldPileState pile;               // grain_by_grain.hold: the whole pile; otherwise pile.pile is the engine's
                                    // state and the rest is empty
};

// A long deposition's checkpoints: after each grain placed, `due()` says whether to hand
// the state to `save`; `resume_from` is a saved state of the same parameters and sample.
struct DepositionCheckpoints {
  const DepositionState* resume_from = nullptr;
  std::function<bool()> due;
  std::function<void(const DepositionState&)> save;
};

// progress(grains placed, steps so far). A run resumed from a checkpoint ends in the same
// bits as one never interrupted.
GrainByGrainResult grain_by_grain(const PrepareParams& params, std::int64_t sample,
                                  const std::function<void(std::int64_t, std::uint64_t)>& progress = {},
                                  const DepositionCheckpoints& checkpoints = {});

}  // namespace gsr::prep
