// Preparation protocols and the relaxation to equilibrium on small packings.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "equilibrium/relax.hpp"
#include "prep/bottom_line.hpp"
#include "prep/grain_by_grain.hpp"
#include "prep/model.hpp"
#include "prep/placement.hpp"
#include "prep/rain_like.hpp"

using namespace gsr;

namespace {

PrepareParams small(const std::string& preparation, std::int64_t n) {
  PrepareParams p;
  p.seed = 7;
  p.preparation = preparation;
  p.grains.count = n;
  if (preparation == "rain-like") p.rain_like = RainLikeParams{};
  else p.grain_by_grain = GrainByGrainParams{};
  return p;
}

// Largest overlap / smallest radius over all pairs with a mobile disc (periodic in x);
// negative when all are strictly apart.
double worst_overlap(const dem::Packing& p) {
  double worst = -1e300;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if (p.fixed[i] && p.fixed[j]) continue;  // the bottom line touches itself
      double dx = p.x[j] - p.x[i];
      dx -= p.width * std::floor(dx / p.width + 0.5);
      const double dy = p.y[j] - p.y[i];
      const double overlap = p.radius[i] + p.radius[j] - std::sqrt(dx * dx + dy * dy);
      worst = std::max(worst, overlap / std::min(p.radius[i], p.radius[j]));
    }
  return worst;
}

}  // namespace

TEST_CASE("bottom line: touching fixed discs whose diameters sum to the width") {
  GrainsParams g;
  RandomStream rng(1);
  const dem::Packing p = prep::bottom_line(40.0, g, rng);
  REQUIRE(p.size() > 10);
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    CHECK(p.fixed[i] == 1);
    CHECK(p.y[i] == 0.0);
    CHECK(p.radius[i] >= 0.5);
    CHECK(p.radius[i] <= 1.0);
    if (i > 0) CHECK(p.x[i] - p.x[i - 1] == doctest::Approx(p.radius[i] + p.radius[i - 1]).epsilon(1e-12));
    sum += 2.0 * p.radius[i];
  }
  CHECK(p.width == doctest::Approx(sum).epsilon(1e-12));
  CHECK(p.width >= 40.0);
  // Across the boundary the last disc touches the first.
  CHECK(p.x[0] + p.width - p.x.back() == doctest::Approx(p.radius[0] + p.radius.back()).epsilon(1e-12));
}

TEST_CASE("model: k_n = kappa P and dt = t_c / n for the smallest pair") {
  const PrepareParams params = small("rain-like", 100);
  const dem::Packing p = prep::rain_like_start(params, 1);
  const dem::EngineParams e = prep::engine_params(params.grains, params.contact, params.integrator, p);
  double weight = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i]) weight += dem::pi * p.radius[i] * p.radius[i];
  CHECK(e.contact.k_n == doctest::Approx(1000.0 * weight / p.width).epsilon(1e-14));
  CHECK(e.contact.k_t == doctest::Approx(0.5 * e.contact.k_n).epsilon(1e-14));
  const double m_min = dem::pi * 0.25 / 2.0;
  CHECK(e.dt == doctest::Approx(dem::pi * std::sqrt(m_min / e.contact.k_n) / 50.0).epsilon(1e-14));
  // The tangential spring: rectangle unless the workflow names the trapezoid.
  CHECK(e.contact.tangential_spring == dem::TangentialSpring::rectangle);
  PrepareParams trapezoid = params;
  trapezoid.contact.tangential_spring = "trapezoid";
  CHECK(prep::engine_params(trapezoid.grains, trapezoid.contact, trapezoid.integrator, p).contact.tangential_spring ==
        dem::TangentialSpring::trapezoid);
  // The normal law: the linear spring unless the workflow names another; an unknown name
  // is refused with its key.
  CHECK(e.contact.normal_law == 0);
  PrepareParams unknown = params;
  unknown.contact.normal_law = "hookean";
  CHECK_THROWS_WITH(prep::normal_law_of(unknown.contact, "w.yaml"), doctest::Contains("contact.normal_law"));
  CHECK_THROWS_WITH(prep::normal_law_of(unknown.contact, "w.yaml"), doctest::Contains("linear"));
  for (std::uint8_t k = 0; k < dem::NormalLaws::size; ++k) {
    PrepareParams named = params;
    named.contact.normal_law = std::string(dem::normal_law_name(k));
    CHECK(prep::engine_params(named.grains, named.contact, named.integrator, p).contact.normal_law == k);
  }
  // The width follows the aspect ratio at the expected solid fraction.
  CHECK(prep::target_width(params.grains, params.box) ==
        doctest::Approx(std::sqrt(4.0 * 100 * dem::pi * (7.0 / 12.0) / 0.82)).epsilon(1e-14));
}

TEST_CASE("rain-like start: N grains on a grid, no overlaps, reproducible, samples differ") {
  const PrepareParams params = small("rain-like", 200);
  const dem::Packing a = prep::rain_like_start(params, 1);
  const dem::Packing b = prep::rain_like_start(params, 1);
  const dem::Packing c = prep::rain_like_start(params, 2);
  std::size_t mobile = 0;
  for (auto f : a.fixed) mobile += f ? 0 : 1;
  CHECK(mobile == 200);
  CHECK(worst_overlap(a) < 0.0);  // strictly apart
  CHECK(a.x == b.x);
  CHECK(a.vx == b.vx);
  CHECK(a.radius == b.radius);
  CHECK(a.radius != c.radius);
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!a.fixed[i]) {
      CHECK(std::fabs(a.vx[i]) <= 0.1 * std::sqrt(0.5));
      CHECK(a.y[i] > 1.0);
    }
}

TEST_CASE("rain-like start: a grid wider than the box is refused") {
  PrepareParams params = small("rain-like", 50);
  params.rain_like->grid_spacing_over_d_max = 1000.0;
  CHECK_THROWS_WITH(prep::rain_like_start(params, 1), doctest::Contains("box too narrow"));
}

TEST_CASE("landing height: a disc dropped over another lands on top of it") {
  dem::Packing p;
  p.width = 20.0;
  p.add(1.0, 5.0, 0.0, true);
  p.add(0.5, 10.0, 0.0, true);
  p.add(0.5, 19.9, 0.0, true);
  dem::EngineParams e;
  e.contact.k_n = 1000.0;
  e.contact.k_t = 500.0;
  e.dt = 1e-3;
  p.add(0.5, 12.0, 5.0, false);  // a mobile disc far away
  const dem::Engine engine(p, e);
  CHECK(prep::landing_height(engine, 0.5, 5.0) == doctest::Approx(1.5));
  CHECK(prep::landing_height(engine, 0.5, 5.6) == doctest::Approx(std::sqrt(2.25 - 0.36)));
  // Periodic: over x = 0.3, the disc at 19.9 is 0.4 away through the boundary.
  CHECK(prep::landing_height(engine, 0.5, 0.3) == doctest::Approx(std::sqrt(1.0 - 0.16)));
}

TEST_CASE("placement: the outer surface and a spot touching one of its grains") {
  // Three discs on a line and one on top of the middle one: seen from above are the two
  // outer ones and the top one, not the middle one it covers.
  const std::vector<double> x = {2.0, 4.0, 6.0, 4.0}, y = {0.0, 0.0, 0.0, 1.9}, r = {1.0, 1.0, 1.0, 1.0};
  const prep::PileView pile{x, y, r, 8.0};
  CHECK(prep::outer_surface(pile, 0.5) == std::vector<std::uint32_t>{0, 2, 3});
  RandomStream rng(11);
  for (int k = 0; k < 50; ++k) {
    const prep::Spot s = prep::surface_contact_spot(pile, 0.5, 0.5, rng);
    CHECK(s.x >= 0.0);
    CHECK(s.x < 8.0);
    double closest = 1e300;  // touches one surface grain (distance R + r), overlaps none
    std::size_t touched = 99;
    for (std::size_t i = 0; i < x.size(); ++i) {
      double dx = s.x - x[i];
      dx -= 8.0 * std::floor(dx / 8.0 + 0.5);
      const double gap = std::sqrt(dx * dx + (s.y - y[i]) * (s.y - y[i])) - 1.5;
      if (gap < closest) closest = gap, touched = i;
    }
    CHECK(closest == doctest::Approx(0.0).epsilon(1e-12));
    CHECK(closest > -1e-12);
    CHECK(touched != 1);
    CHECK(s.y >= y[touched]);  // on the upper half of the grain it touches
  }
  // The drop rule lands on the highest grain under x, as landing_height says.
  RandomStream a(3), b(3);
  const prep::Spot d = prep::drop_spot(pile, 0.5, a);
  const double x0 = b.uniform(0.0, 8.0);
  CHECK(d.x == x0);
  CHECK(d.y == prep::landing_height(x, y, r, 8.0, 0.5, x0));
}

TEST_CASE("grain-by-grain with the surface-contact placement: a whole pile, reproducible, not the drop's") {
  PrepareParams params = small("grain-by-grain", 40);
  params.grain_by_grain->placement = "surface-contact";
  const auto result = prep::grain_by_grain(params, 1);
  const dem::Engine engine(result.snapshot, result.params);
  const auto z = engine.contacts_per_disc();
  for (std::size_t i = 0; i < z.size(); ++i)
    if (!engine.state().fixed[i]) CHECK(z[i] >= 1);
  const auto again = prep::grain_by_grain(params, 1);
  CHECK(again.snapshot.x[0] == result.snapshot.x[0]);
  params.grain_by_grain->placement.clear();
  CHECK(prep::grain_by_grain(params, 1).snapshot.x[0] != result.snapshot.x[0]);
}

TEST_CASE("grain-by-grain deposition of a small pile: every grain touches, none overlaps much") {
  PrepareParams params = small("grain-by-grain", 40);
  const auto result = prep::grain_by_grain(params, 1);
  const dem::Engine engine(result.snapshot, result.params);
  const auto z = engine.contacts_per_disc();
  std::size_t mobile = 0;
  for (std::size_t i = 0; i < z.size(); ++i)
    if (!engine.state().fixed[i]) {
      ++mobile;
      CHECK(z[i] >= 1);
    }
  CHECK(mobile == 40);
  CHECK(result.steps >= 40 * 100);
  // Same seed, same bits.
  const auto again = prep::grain_by_grain(params, 1);
  CHECK(again.snapshot.x[0] == result.snapshot.x[0]);
  CHECK(again.steps == result.steps);
}

TEST_CASE("grain-by-grain with buried grains held: the engine follows the surface, the released pile is whole") {
  PrepareParams params = small("grain-by-grain", 200);
  params.box.layer_aspect_ratio = 1.0;  // a tall pile: about ten largest diameters
  params.grain_by_grain->hold = HoldParams{.depth_over_d_max = 2.0};
  const auto held = prep::grain_by_grain(params, 1);
  params.grain_by_grain->hold.reset();
  const auto exact = prep::grain_by_grain(params, 1);
  MESSAGE("held at the end: " << held.held_at_end << " of 200; disc-steps " << held.disc_steps << " vs "
                              << exact.disc_steps << " with every grain integrated");
  CHECK(held.held_at_end > 50);
  CHECK(exact.held_at_end == 0);
  CHECK(held.disc_steps < exact.disc_steps * 3 / 4);
  // The released pile: every grain mobile again (only the bottom fixed), the held ones at
  // rest, every grain touching, no large overlap, the contact history intact.
  REQUIRE(held.snapshot.radius.size() == exact.snapshot.radius.size());
  CHECK(std::count(held.snapshot.fixed.begin(), held.snapshot.fixed.end(), 1) ==
        std::count(exact.snapshot.fixed.begin(), exact.snapshot.fixed.end(), 1));
  bool ordered = true;  // pairs strictly ascending in (i, j): none lost twice, none twice
  for (std::size_t k = 1; k < held.snapshot.pairs.size(); ++k) {
    const auto &a = held.snapshot.pairs[k - 1], &b = held.snapshot.pairs[k];
    ordered = ordered && (a.i < b.i || (a.i == b.i && a.j < b.j));
  }
  CHECK(ordered);
  dem::Engine engine(held.snapshot, held.params);
  engine.run(1000);  // the first step rebuilds the neighbour list over the whole pile
  const auto z = engine.contacts_per_disc();
  for (std::size_t i = 0; i < z.size(); ++i)
    if (!engine.state().fixed[i]) CHECK(z[i] >= 1);
  dem::Packing p;
  p.width = held.snapshot.width;
  for (std::size_t i = 0; i < held.snapshot.radius.size(); ++i)
    p.add(held.snapshot.radius[i], held.snapshot.x[0][i], held.snapshot.y[0][i], held.snapshot.fixed[i] != 0);
  CHECK(worst_overlap(p) < 0.05);
  std::size_t sticking_springs = 0;
  for (const auto& c : held.snapshot.pairs) sticking_springs += c.touching && c.xi != 0.0;
  CHECK(sticking_springs > 200);
  // Same seed, same bits.
  params.grain_by_grain->hold = HoldParams{.depth_over_d_max = 2.0};
  const auto again = prep::grain_by_grain(params, 1);
  CHECK(again.snapshot.x[0] == held.snapshot.x[0]);
  CHECK(again.steps == held.steps);
}

TEST_CASE("grain-by-grain with the load-following release: held grains set free as the load reaches them") {
  PrepareParams params = small("grain-by-grain", 200);
  params.box.layer_aspect_ratio = 1.0;  // a tall pile: about ten largest diameters
  params.grain_by_grain->hold = HoldParams{.depth_over_d_max = 2.0};
  const auto held = prep::grain_by_grain(params, 1);
  params.grain_by_grain->hold->release_force_change = 1.0;
  const auto released = prep::grain_by_grain(params, 1);
  MESSAGE("releases " << released.releases << ", held at the end " << released.held_at_end << " (without release "
                      << held.held_at_end << "); disc-steps " << released.disc_steps << " vs " << held.disc_steps);
  CHECK(held.releases == 0);
  CHECK(released.releases > 0);
  CHECK(released.held_at_end > 0);
  CHECK(released.disc_steps > held.disc_steps);  // the released grains are integrated again
  // A threshold no load change reaches holds exactly as no release does: the same bits.
  params.grain_by_grain->hold->release_force_change = 1e6;
  const auto never = prep::grain_by_grain(params, 1);
  CHECK(never.releases == 0);
  CHECK(never.snapshot.x[0] == held.snapshot.x[0]);
  CHECK(never.steps == held.steps);
  // The released pile is whole: every grain touching after a short run, and the same
  // seed gives the same bits.
  dem::Engine engine(released.snapshot, released.params);
  engine.run(1000);
  const auto z = engine.contacts_per_disc();
  for (std::size_t i = 0; i < z.size(); ++i)
    if (!engine.state().fixed[i]) CHECK(z[i] >= 1);
  params.grain_by_grain->hold->release_force_change = 1.0;
  const auto again = prep::grain_by_grain(params, 1);
  CHECK(again.snapshot.x[0] == released.snapshot.x[0]);
  CHECK(again.snapshot.pairs.size() == released.snapshot.pairs.size());
  CHECK(again.releases == released.releases);
}

TEST_CASE("grain-by-grain with an active region: surface grains away from the landing site held, none passed into") {
  PrepareParams params = small("grain-by-grain", 300);  // a wide layer (aspect 4): about 24 d_max wide
  params.grain_by_grain->hold = HoldParams{.depth_over_d_max = 2.0, .release_force_change = 1.0};
  const auto depth_only = prep::grain_by_grain(params, 1);
  params.grain_by_grain->hold->active_region = ActiveRegionParams{.half_width_over_d_max = 3.0};
  const auto active = prep::grain_by_grain(params, 1);
  MESSAGE("held at the end " << active.held_at_end << " (depth only " << depth_only.held_at_end << "), set free near a "
                             << "placed grain " << active.wakes << "; disc-steps " << active.disc_steps << " vs "
                             << depth_only.disc_steps);
  CHECK(depth_only.wakes == 0);
  CHECK(active.wakes > 0);
  CHECK(active.disc_steps < depth_only.disc_steps);
  // No grain passed into a held one, and the same seed gives the same bits. (Not asserted:
  // every grain touching after a short run. Surface grains held while what they rest on
  // settles are left hanging, and equilibrate has to drop them: docs/fast-model.md.)
  dem::Packing p;
  p.width = active.snapshot.width;
  for (std::size_t i = 0; i < active.snapshot.radius.size(); ++i)
    p.add(active.snapshot.radius[i], active.snapshot.x[0][i], active.snapshot.y[0][i], active.snapshot.fixed[i] != 0);
  CHECK(worst_overlap(p) < 0.05);
  const auto again = prep::grain_by_grain(params, 1);
  CHECK(again.snapshot.x[0] == active.snapshot.x[0]);
  CHECK(again.wakes == active.wakes);
}

TEST_CASE("relaxation: a small rain-like packing reaches the five tests; a tiny budget does not") {
  const PrepareParams params = small("rain-like", 60);
  const dem::Packing start = prep::rain_like_start(params, 1);
  const dem::EngineParams e = prep::engine_params(params.grains, params.contact, params.integrator, start);
  EquilibriumParams eq;
  {
    dem::Engine engine(start, e);
    const auto short_run = equilibrium::relax(engine, 100, 1000, equilibrium::thresholds_for(eq, engine));
    CHECK_FALSE(short_run.reached);
    CHECK(short_run.steps == 1000);
    CHECK(equilibrium::summary(short_run.last).find("failing:") == 0);
  }
  dem::Engine engine(start, e);
  const auto t = equilibrium::thresholds_for(eq, engine);
  const auto result = equilibrium::relax(engine, 100, 2'000'000, t);
  REQUIRE(result.reached);
  const auto sample = equilibrium::observe(engine, {0, 0}, 2);
  CHECK(sample.sliding == 0);
  CHECK(std::fabs(sample.bottom_force_y - sample.load_y) <= 1e-4 * std::fabs(sample.load_y));
  CHECK(sample.min_contacts >= 2);
  CHECK(sample.kinetic_energy_per_grain < t.kinetic_energy_per_grain);
  MESSAGE("60-grain rain-like packing: equilibrium after " << result.steps << " steps");
}

TEST_CASE("grain-by-grain with its own integrator: deposited by Verlet, handed on in the workflow's Gear") {
  PrepareParams params = small("grain-by-grain", 40);
  params.grain_by_grain->integrator = DepositionIntegratorParams{};  // velocity Verlet, t_c/16, 32 steps
  const auto result = prep::grain_by_grain(params, 1);
  const auto gear = prep::grain_by_grain(small("grain-by-grain", 40), 1);
  // The model handed on is the workflow's: Gear at t_c/50.
  CHECK(result.params.scheme == dem::Scheme::gear4);
  CHECK(result.params.dt == gear.params.dt);
  // The deposition ran at t_c/16: its steps count 32 at a time, a third of Gear's for the
  // same physical waits.
  CHECK(result.steps % 32 == 0);
  CHECK(result.steps < gear.steps / 2);
  // The state continues in the workflow's integrator: the velocities are the same physical
  // ones (q1 = h v rescaled to the new h), no third derivative is invented, and every
  // grain touches.
  dem::Engine engine(result.snapshot, result.params);
  for (std::size_t i = 0; i < result.snapshot.radius.size(); ++i) CHECK(result.snapshot.x[3][i] == 0.0);
  engine.run(100);
  const auto z = engine.contacts_per_disc();
  for (std::size_t i = 0; i < z.size(); ++i)
    if (!engine.state().fixed[i]) CHECK(z[i] >= 1);
  // Same seed, same bits.
  const auto again = prep::grain_by_grain(params, 1);
  CHECK(again.snapshot.x[1] == result.snapshot.x[1]);
}
