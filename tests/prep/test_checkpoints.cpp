// A grain-by-grain deposition resumed from the state saved after any grain ends in the bits
// of the run never interrupted: the exact procedure, held grains with the load-following
// release, and an active region (the held pile's every kind of state). Likewise a
// relaxation resumed from the state saved after a check.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "core/error.hpp"
#include "equilibrium/relax.hpp"
#include "helpers.hpp"
#include "prep/grain_by_grain.hpp"
#include "prep/model.hpp"
#include "prep/rain_like.hpp"

using namespace gsr;

namespace {

PrepareParams deposition(const std::string& kind) {
  PrepareParams p;
  p.seed = 11;
  p.preparation = "grain-by-grain";
  p.grains.count = 160;
  p.grain_by_grain = GrainByGrainParams{};
  if (kind == "held") p.grain_by_grain->hold = HoldParams{.depth_over_d_max = 2.0, .release_force_change = 1.0};
  if (kind == "active region")
    p.grain_by_grain->hold = HoldParams{.depth_over_d_max = 2.0, .release_force_change = 1.0,
                                        .active_region = ActiveRegionParams{.half_width_over_d_max = 3.0}};
  return p;
}

}  // namespace

TEST_CASE("grain-by-grain: a deposition resumed from any checkpoint ends in the same bits") {
  for (const std::string kind : {"exact", "held", "active region"}) {
    CAPTURE(kind);
    const PrepareParams params = deposition(kind);
    // The run never interrupted, saving its state after every 23rd grain.
    std::vector<prep::DepositionState> saved;
    std::int64_t asked = 0;
    const prep::DepositionCheckpoints every_23rd{
        .due = [&] { return ++asked % 23 == 0; },
        .save = [&](const prep::DepositionState& s) { saved.push_back(s); }};
    const prep::GrainByGrainResult straight = prep::grain_by_grain(params, 1, {}, every_23rd);
    const prep::GrainByGrainResult plain = prep::grain_by_grain(params, 1);
    REQUIRE(saved.size() == 6);  // after grains 24, 47, ... 139 (the first is on the bottom line)
    CHECK(saved.front().placed == 24);
    CHECK(dem::test::same_state(straight.snapshot, plain.snapshot));  // saving changes nothing
    CHECK(saved.front().pile.held.empty() == (kind == "exact"));
    for (const prep::DepositionState* from : {&saved.front(), &saved.back()}) {
      CAPTURE(from->placed);
      const prep::GrainByGrainResult resumed = prep::grain_by_grain(params, 1, {}, {.resume_from = from});
      CHECK(dem::test::same_state(resumed.snapshot, straight.snapshot));
      CHECK(resumed.steps == straight.steps);
      CHECK(resumed.disc_steps == straight.disc_steps);
      CHECK(resumed.releases == straight.releases);
      CHECK(resumed.wakes == straight.wakes);
      CHECK(resumed.held_at_end == straight.held_at_end);
    }
    if (kind == "held") CHECK(straight.releases > 0);
    if (kind == "active region") CHECK(straight.wakes > 0);
  }
}

TEST_CASE("grain-by-grain: a state these parameters cannot have made is refused") {
  const PrepareParams held = deposition("held");
  std::vector<prep::DepositionState> saved;
  prep::grain_by_grain(held, 1, {},
                       {.due = [] { return true; }, .save = [&](const prep::DepositionState& s) {
                          if (saved.empty()) saved.push_back(s);
                        }});
  REQUIRE(saved.size() == 1);
  // A held pile's state handed to the exact procedure, and a count of grains past the pile's.
  CHECK_THROWS_AS(prep::grain_by_grain(deposition("exact"), 1, {}, {.resume_from = &saved[0]}), Error);
  prep::DepositionState too_many = saved[0];
  too_many.placed = held.grains.count + 1;
  CHECK_THROWS_AS(prep::grain_by_grain(held, 1, {}, {.resume_from = &too_many}), Error);
  // A period, a step or a bottom line other than these parameters give: bad input (it comes
  // from a file), refused before any bin or force is built from it.
  const auto refused_as_input = [&](const prep::DepositionState& s) {
    try {
      prep::grain_by_grain(held, 1, {}, {.resume_from = &s});
    } catch (const Error& e) {
      return e.kind() == ErrorKind::bad_input;
    }
    return false;
  };
  prep::DepositionState wide = saved[0];
  wide.pile.pile.width = 1e300;
  CHECK(refused_as_input(wide));
  prep::DepositionState other_step = saved[0];
  other_step.pile.pile.dt *= 2.0;
  CHECK(refused_as_input(other_step));
  prep::DepositionState moved = saved[0];
  moved.pile.pile.y[0][0] += 0.25;  // disc 0 is the bottom line's first, fixed
  REQUIRE(moved.pile.pile.fixed[0]);
  CHECK(refused_as_input(moved));
  CHECK_FALSE(refused_as_input(saved[0]));
}

TEST_CASE("relaxation: resumed from any checkpoint, it ends in the same bits") {
  PrepareParams params;
  params.seed = 5;
  params.preparation = "rain-like";
  params.grains.count = 60;
  params.rain_like = RainLikeParams{};
  const dem::Packing start = prep::rain_like_start(params, 1);
  const dem::EngineParams model = prep::engine_params(params.grains, params.contact, params.integrator, start);
  const EquilibriumParams eq;
  dem::Engine straight_engine(start, model);
  const auto thresholds = equilibrium::thresholds_for(eq, straight_engine);
  std::vector<equilibrium::RelaxState> saved;
  std::uint64_t asked = 0;
  const equilibrium::RelaxCheckpoints every_50th{.due = [&] { return ++asked % 50 == 0; },
                                                 .save = [&](const equilibrium::RelaxState& s) { saved.push_back(s); }};
  const auto straight = equilibrium::relax(straight_engine, 100, 2'000'000, thresholds, {}, nullptr, every_50th);
  REQUIRE(straight.reached);
  REQUIRE(saved.size() >= 2);
  dem::Engine plain_engine(start, model);
  const auto plain = equilibrium::relax(plain_engine, 100, 2'000'000, thresholds);
  CHECK(dem::test::same_state(straight_engine.snapshot(), plain_engine.snapshot()));  // saving changes nothing
  CHECK(plain.steps == straight.steps);
  for (const equilibrium::RelaxState* from : {&saved.front(), &saved.back()}) {
    CAPTURE(from->steps);
    dem::Engine engine(start, model);  // its state is replaced by the checkpoint's
    const auto resumed = equilibrium::relax(engine, 100, 2'000'000, thresholds, {}, nullptr, {.resume_from = from});
    CHECK(resumed.reached);
    CHECK(resumed.steps == straight.steps);
    CHECK(resumed.checks == straight.checks);
    CHECK(dem::test::same_state(engine.snapshot(), straight_engine.snapshot()));
  }
  MESSAGE("relaxation of " << straight.steps << " steps, states saved after " << saved.front().steps << " to "
                           << saved.back().steps);
}
