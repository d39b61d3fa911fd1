// The static finish of a relaxation: a settling pile solved for static equilibrium on its
// contact network and put at rest passes the five equilibrium tests at the next check,
// sooner than the dynamics alone gets there, and at nearly the same place.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "equilibrium/relax.hpp"
#include "helpers.hpp"
#include "response/static_finish.hpp"

using namespace gsr;

namespace {

struct Pile {
  dem::EngineParams params;
  dem::Packing packing;
};

Pile pile() {
  Pile p;
  p.packing = dem::test::grid_packing(120, 16.0, 2.05, 2.2, 0.05, 7);
  p.params = dem::test::paper_params(p.packing);
  return p;
}

equilibrium::Thresholds thresholds(const dem::Engine& e) {
  EquilibriumParams q;
  return equilibrium::thresholds_for(q, e);
}

}  // namespace

TEST_CASE("static finish: the solved pile passes the five tests at the next check") {
  const Pile p = pile();
  dem::Engine e(p.packing, p.params);
  const auto t = thresholds(e);
  // Settling, not settled: run until the contact network stops changing.
  for (int block = 0; block < 400; ++block) {
    e.take_contact_changes();
    e.run(2000);
    const auto c = e.take_contact_changes();
    if (block > 20 && c.made == 0 && c.broken == 0) break;
  }
  e.take_contact_changes();
  e.run(100);
  const auto before = equilibrium::evaluate(equilibrium::observe(e, e.take_contact_changes(), t.min_contacts), t);
  const response::StaticFinish f = response::finish_statically(e, 1e-10);
  REQUIRE_MESSAGE(f.applied, f.why_not);
  CHECK(e.kinetic_energy() == 0.0);
  e.run(100);
  const auto after = equilibrium::evaluate(equilibrium::observe(e, e.take_contact_changes(), t.min_contacts), t);
  MESSAGE("before: " << equilibrium::summary(before) << "; after: " << equilibrium::summary(after));
  CHECK(equilibrium::all_hold(after));
}

TEST_CASE("static finish: relax reaches equilibrium in fewer steps, at nearly the dynamic state") {
  const Pile p = pile();
  dem::Engine dynamic(p.packing, p.params), finished(p.packing, p.params);
  const auto t = thresholds(dynamic);
  const auto plain = equilibrium::relax(dynamic, 100, 20'000'000, t);
  equilibrium::Finisher finisher{.kinetic_energy_per_grain = 1e3 * t.kinetic_energy_per_grain,
                                 .retry_after_steps = 10'000,
                                 .attempt = [](dem::Engine& e) { return response::finish_statically(e, 1e-10).applied; }};
  const auto fast = equilibrium::relax(finished, 100, 20'000'000, t, {}, &finisher);
  REQUIRE(plain.reached);
  REQUIRE(fast.reached);
  MESSAGE("steps: dynamics " << plain.steps << ", with the static finish " << fast.steps << " ("
                             << fast.finishes_applied << " of " << fast.finish_attempts << " attempts applied)");
  CHECK(fast.finishes_applied >= 1);
  CHECK(fast.steps < plain.steps);
  // The two end states: every grain within a small fraction of its radius of the other.
  double largest = 0.0;
  for (std::size_t i = 0; i < dynamic.size(); ++i)
    largest = std::max(largest, std::hypot(dynamic.x(i) - finished.x(i), dynamic.y(i) - finished.y(i)) /
                                    dynamic.state().radius[i]);
  MESSAGE("largest displacement between the two end states: " << largest << " radii");
  CHECK(largest < 0.05);
}

TEST_CASE("static finish: springs the solve leaves on the Coulomb cap are drawn inside it") {
  // A disc in the V of two fixed discs, its two springs set beyond the cap: the solve lets
  // them slide to the cap, where the engine would count them as sliding at rest; the
  // finish draws them just inside and solves again with both sticking.
  dem::Packing p;
  p.width = 10.0;
  p.add(0.5, 0.0, 0.0, true);
  p.add(0.5, 1.2, 0.0, true);
  p.add(0.5, 0.6, std::sqrt(0.999 * 0.999 - 0.36), false);
  const dem::EngineParams params = dem::test::paper_params(p);
  dem::EngineSnapshot snap = dem::Engine(p, params).snapshot();
  std::size_t set = 0;
  for (dem::ContactRecord& r : snap.pairs)
    if (r.touching) {
      // f_t = -k_t xi; both springs pushing the disc up along their tangent, ten times the cap
      r.xi = (r.i == 0 ? -1.0 : 1.0) * 10.0 * params.contact.mu * params.contact.k_n * 1e-3 / params.contact.k_t;
      ++set;
    }
  REQUIRE(set == 2);
  dem::Engine e(snap, params);
  const response::StaticFinish f = response::finish_statically(e, 1e-10);
  REQUIRE_MESSAGE(f.applied, f.why_not);
  MESSAGE("springs drawn inside the cap: " << f.drawn_inside_cap << ", Newton iterations " << f.polish.iterations);
  CHECK(f.drawn_inside_cap == 2);
  e.run(100);
  CHECK(e.sliding_contacts() == 0);
  CHECK(e.touching_contacts() == 2);
}
