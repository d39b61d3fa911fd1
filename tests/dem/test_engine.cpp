// Engine: a settled packing carries its weight, exact continuation through a snapshot,
// blow-up detection, external forces bit for bit, the skin test,
// the same bits at every vector width.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "core/error.hpp"
#include "dem/engine.hpp"
#include "dem/retime.hpp"
#include "dem/timestep.hpp"
#include "dem/vector_width.hpp"
#include "helpers.hpp"

using namespace gsr::dem;

TEST_CASE("A settled packing carries its weight on the fixed bottom") {
  const Packing p = test::grid_packing(150, 20.0, 2.05, 2.2, 0.1, 7);
  const EngineParams e = test::paper_params(p);
  Engine eng(p, e);
  const double weight = eng.total_weight();
  const double ke_tol = 1e-12 * weight * 1.5;  // KE per total weight x mean diameter
  bool settled = false;
  double rel = 1.0;
  std::size_t blocks = 0;
  for (; blocks < 400 && !settled; ++blocks) {
    eng.run(1000);
    // The bottom is pushed down by the weight: F_y(fixed) = -W.
    rel = std::fabs(-eng.total_force_on_fixed().y - weight) / weight;
    settled = eng.kinetic_energy() < ke_tol;
  }
  std::printf("settled packing: %zu discs, %zu steps, KE %.3e, |F_bottom - W|/W = %.3e, "
              "F_bottom,x/W = %.3e, contacts %zu, sliding %zu\n",
              eng.size(), std::size_t(eng.step_count()), eng.kinetic_energy(), rel,
              eng.total_force_on_fixed().x / weight,
              eng.touching_contacts(), eng.sliding_contacts());
  REQUIRE(settled);
  CHECK(rel < 1e-6);
  // Horizontal balance is looser: the shear modes of the packing on its base are damped
  // only through the normal dashpots (no tangential dashpot); observed ~3e-5 W here.
  CHECK(std::fabs(eng.total_force_on_fixed().x) < 1e-4 * weight);
  // Every mobile disc is supported by at least one contact.
  const auto z = eng.contacts_per_disc();
  for (std::size_t i = 0; i < eng.size(); ++i)
    if (!eng.state().fixed[i]) CHECK(z[i] >= 1);
}


TEST_CASE("Exact continuation: N steps = N/2 + snapshot + restore + N/2, bit for bit") {
  // A dense, agitated packing: many contacts, some sliding, neighbour rebuilds in both halves.
  // Start: 120 discs dropped with random velocities and piled up for 20000 steps.
  const Packing p = test::grid_packing(120, 16.0, 2.02, 2.1, 1.0, 11);
  for (Scheme s : {Scheme::gear4, Scheme::velocity_verlet}) {
    CAPTURE(int(s));
    EngineParams e = test::paper_params(p);
    e.scheme = s;
    auto [n, straight, first] = test::split_run(p, e);
    const EngineSnapshot mid = first.snapshot();
    std::printf("continuation (%s): at the snapshot %zu contacts, %zu sliding, %zu rebuilds\n",
                s == Scheme::gear4 ? "gear" : "vv", first.touching_contacts(),
                first.sliding_contacts(), first.neighbor_rebuilds());
    CHECK(first.touching_contacts() > 100);
    CHECK(first.sliding_contacts() > 0);
    Engine second(mid, e);
    const std::size_t rebuilds_before = second.neighbor_rebuilds();
    second.run(n - n / 2);
    CHECK(second.neighbor_rebuilds() > rebuilds_before);
    CHECK(test::same_state(straight.snapshot(), second.snapshot()));
    // The comparison can fail: one more step differs.
    first.run(n - n / 2 + 1);
    CHECK_FALSE(test::same_state(straight.snapshot(), first.snapshot()));
  }
}

TEST_CASE("Every vector width of the integrator gives the same bits") {
  // 120 discs dropped with random velocities onto the bottom line, 6000 steps: the
  // integrator runs under each width this CPU has (GSR_VECTOR_WIDTH), the states must be
  // identical. On a CPU without AVX2 there is only the baseline to compare.
  const Packing p = test::grid_packing(120, 16.0, 2.02, 2.1, 1.0, 11);
  const auto widths = supported_vector_widths();
  std::printf("vector widths on this CPU:");
  for (VectorWidth w : widths) std::printf(" %s", vector_width_name(w));
  std::printf("\n");
  for (Scheme s : {Scheme::gear4, Scheme::velocity_verlet}) {
    CAPTURE(int(s));
    EngineParams e = test::paper_params(p);
    e.scheme = s;
    std::vector<EngineSnapshot> states;
    for (VectorWidth w : widths) {
      setenv("GSR_VECTOR_WIDTH", vector_width_name(w), 1);
      Engine engine(p, e);
      engine.run(6000);
      states.push_back(engine.snapshot());
    }
    unsetenv("GSR_VECTOR_WIDTH");
    for (std::size_t k = 1; k < states.size(); ++k) {
      CAPTURE(vector_width_name(widths[k]));
      CHECK(test::same_state(states[0], states[k]));
    }
  }
  setenv("GSR_VECTOR_WIDTH", "avx1024", 1);
  CHECK_THROWS_WITH_AS(Engine(p, test::paper_params(p)), doctest::Contains("GSR_VECTOR_WIDTH"), gsr::Error);
  unsetenv("GSR_VECTOR_WIDTH");
}

TEST_CASE("Restoring a snapshot with other parameters is refused") {
  const Packing p = test::grid_packing(20, 12.0, 2.05, 2.2, 0.1, 3);
  EngineParams e = test::paper_params(p);
  const EngineSnapshot s = Engine(p, e).snapshot();
  EngineParams other = e;
  other.dt = 0.5 * e.dt;
  CHECK_THROWS_AS(Engine(s, other), gsr::Error);
  other = e;
  other.scheme = Scheme::velocity_verlet;
  CHECK_THROWS_AS(Engine(s, other), gsr::Error);
  EngineSnapshot broken = s;
  broken.x[2].pop_back();
  CHECK_THROWS_AS(Engine(broken, e), gsr::Error);
}

TEST_CASE("Blow-up is detected and reported") {
  // A large initial overlap pumps energy in only through a far too stiff spring; we force
  // instability by restoring with a stiffness the time step cannot resolve.
  const Packing p = test::grid_packing(40, 12.0, 2.0, 1.5, 0.5, 5);
  EngineParams e = test::paper_params(p);
  EngineSnapshot s = Engine(p, e).snapshot();
  EngineParams stiff = e;
  stiff.contact.k_n *= 1e4;  // the dt check bypassed: the blow-up guard must act
  stiff.contact.k_t *= 1e4;
  CHECK_THROWS_AS(Engine(s, stiff), gsr::Error);  // refused by default
  Engine eng(s, stiff, Engine::TimeStepCheck::bypass);
  try {
    eng.run(200000);
    FAIL("no blow-up detected");
  } catch (const gsr::Error& err) {
    CHECK(err.kind() == gsr::ErrorKind::internal);
    CHECK(std::string(err.what()).find("blow-up") != std::string::npos);
  }
}

TEST_CASE("Bad parameters are refused with the key") {
  const Packing p = test::grid_packing(5, 12.0, 2.05, 2.2, 0.1, 3);
  EngineParams e = test::paper_params(p);
  e.contact.mu = -1.0;
  try {
    Engine eng(p, e);
    FAIL("accepted mu < 0");
  } catch (const gsr::Error& err) {
    CHECK(err.context().key == "contact.mu");
    CHECK(err.exit_code() == 2);
  }
  e = test::paper_params(p);
  Packing narrow = p;
  narrow.width = 3.0;
  CHECK_THROWS_AS(Engine(narrow, e), gsr::Error);
  // The trapezoid spring with the half-step velocity (half a step late: it drives the
  // tangential modes); with the extrapolated velocity and with Gear it is accepted.
  e = test::paper_params(p);
  e.contact.tangential_spring = TangentialSpring::trapezoid;
  e.scheme = Scheme::velocity_verlet;
  e.verlet_velocity = VerletVelocity::half_step;
  try {
    Engine eng(p, e);
    FAIL("accepted the trapezoid spring with the half-step velocity");
  } catch (const gsr::Error& err) {
    CHECK(err.context().key == "contact.tangential_spring");
    CHECK(err.exit_code() == 2);
  }
  e.verlet_velocity = VerletVelocity::extrapolated;
  CHECK_NOTHROW(Engine(p, e));
  e.scheme = Scheme::gear4;
  CHECK_NOTHROW(Engine(p, e));
}

namespace {
// 150 discs settled on the bottom line (kinetic energy < 1e-12 of the weight x mean
// diameter), built once for the stability tests.
const EngineSnapshot& settled_pile() {
  static const EngineSnapshot s = [] {
    const Packing p = test::grid_packing(150, 20.0, 2.05, 2.2, 0.1, 7);
    Engine eng(p, test::paper_params(p));
    for (int blocks = 0; blocks < 400 && !(eng.kinetic_energy() < 1.5e-12 * eng.total_weight()); ++blocks)
      eng.run(1000);
    REQUIRE(eng.kinetic_energy() < 1.5e-12 * eng.total_weight());
    return eng.snapshot();
  }();
  return s;
}

// The settled pile under another scheme and damping ratio, every mobile disc given a
// random velocity up to 1e-3 (so that every mode is excited), at dt_over_limit times the
// largest time step the engine accepts for it (the check bypassed, to go past it).
Engine perturbed_pile(Scheme scheme, VerletVelocity vv, double zeta, double dt_over_limit) {
  EngineSnapshot base = settled_pile();
  EngineParams e;
  {
    Packing p;
    p.width = base.width;
    for (std::size_t i = 0; i < base.radius.size(); ++i)
      p.add(base.radius[i], base.x[0][i], base.y[0][i], base.fixed[i] != 0);
    e = test::paper_params(p);
  }
  e.scheme = scheme;
  e.verlet_velocity = vv;
  e.contact.zeta = zeta;  // the engine recomputes every pair's damping from it
  std::mt19937_64 g(3);
  for (std::size_t i = 0; i < base.radius.size(); ++i)
    if (!base.fixed[i]) {
      base.x[1][i] += 1e-3 * (2.0 * test::uniform(g) - 1.0) * base.dt;
      base.y[1][i] += 1e-3 * (2.0 * test::uniform(g) - 1.0) * base.dt;
    }
  const ParticleState discs = disc_properties(base, e.density);
  e.dt = dt_over_limit *
         stability_margin(e.contact, scheme, vv, smallest_pair_mass(discs), largest_pair_mass(discs), 1.0).dt_max;
  return Engine(retimed(base, e.dt, scheme), e, Engine::TimeStepCheck::bypass);
}
}  // namespace

TEST_CASE("On a settled pile the largest accepted time step is stable; far past it, no valid state") {
  // The engine's limit is its single-contact limit times kPackingStabilityFactor; the
  // first half is the packing-level guarantee that factor buys (docs/stability.md has the
  // measured map of where these packings really become unstable).
  // Unstable modes grow from the perturbation by orders of magnitude within a few thousand
  // steps; stable ones keep or lose their energy.
  const std::pair<Scheme, VerletVelocity> schemes[] = {{Scheme::gear4, VerletVelocity::extrapolated},
                                                       {Scheme::velocity_verlet, VerletVelocity::extrapolated},
                                                       {Scheme::velocity_verlet, VerletVelocity::half_step}};
  for (const auto& entry : schemes) {
    const Scheme scheme = entry.first;  // not a structured binding: clang 14 cannot capture one
    const VerletVelocity vv = entry.second;
    for (double zeta : {0.0, 0.1, 1.0}) {
      CAPTURE(int(scheme));
      CAPTURE(int(vv));
      CAPTURE(zeta);
      Engine stable = perturbed_pile(scheme, vv, zeta, 0.999);
      const double ke0 = stable.kinetic_energy();
      CHECK_NOTHROW(stable.run(20000));
      CHECK(stable.kinetic_energy() < 10.0 * ke0);
      // Far past the limit (4x, twice the single-contact limit). Either the blow-up guard
      // stops the run with an error, or -- when the instability saturates because the
      // contacts it shakes open carry no tension (Gear at zeta = 1: kinetic energy ~1e-4
      // <m> g <d> per grain, far below the guard's threshold) -- the pile is left boiling:
      // contacts keep opening and the kinetic energy stays orders above the perturbation,
      // so the equilibrium tests (no contact change, kinetic energy) never hold and no stage
      // writes it as a packing (equilibrate fails after max_steps, exit 1, no artifact).
      Engine unstable = perturbed_pile(scheme, vv, zeta, 4.0);
      const double ke_start = unstable.kinetic_energy();
      bool stopped = false;
      try {
        unstable.run(200000);
      } catch (const gsr::Error& err) {
        stopped = true;
        CHECK(err.kind() == gsr::ErrorKind::internal);
        CHECK(std::string(err.what()).find("blow-up") != std::string::npos);
      }
      if (!stopped) {
        unstable.take_contact_changes();
        unstable.run(1000);
        const ContactChanges c = unstable.take_contact_changes();
        MESSAGE("not stopped by the guard: KE / KE0 = " << unstable.kinetic_energy() / ke_start
                << ", contacts made " << c.made << ", broken " << c.broken << " in 1000 steps");
        CHECK(unstable.kinetic_energy() > 1e3 * ke_start);
        CHECK(c.made + c.broken > 0);
      }
    }
  }
}

TEST_CASE("External forces reach the force arrays bit for bit, -0 included, through snapshots") {
  Packing p;
  p.width = 40.0;
  for (int k = 0; k < 4; ++k) p.add(0.5, 1.0 + 5.0 * k, 3.0, false);  // apart: no contacts
  EngineParams e;
  e.gravity = 0.0;
  e.contact.k_n = 1000.0;
  e.contact.k_t = 500.0;
  e.dt = 1e-3;
  Engine eng(p, e);
  eng.set_external_force(1, -0.0, 0.5);
  eng.set_external_force(2, 0.25, -0.0);
  eng.set_external_force(3, 0.75, 0.0);
  eng.set_external_force(3, 0.0, 0.0);  // cleared again
  eng.run(3);
  auto bits = [](double v) { return std::signbit(v) ? -1 : (v == 0.0 ? 0 : 1); };
  CHECK(bits(eng.force_x()[1]) == -1);  // -0 stays -0
  CHECK(eng.force_y()[1] == 0.5);
  CHECK(eng.force_x()[2] == 0.25);
  CHECK(bits(eng.force_y()[2]) == -1);
  CHECK(bits(eng.force_x()[3]) == 0);
  CHECK(bits(eng.force_x()[0]) == 0);
  Engine again(eng.snapshot(), e);
  again.run(2);
  CHECK(bits(again.force_x()[1]) == -1);
  CHECK(again.force_x()[2] == 0.25);
  CHECK(bits(again.force_y()[2]) == -1);
  CHECK(bits(again.force_x()[3]) == 0);
}

TEST_CASE("The skin test sees a disc that moved, in a block of 256 discs or in the rest") {
  ParticleState s;
  s.resize(300);
  for (std::size_t i = 0; i < 300; ++i) {
    s.set_disc(i, 0.5, 1.0, false);
    s.x[0][i] = 1.1 * double(i % 100);
    s.y[0][i] = 1.1 * double(i / 100);
  }
  const Box box{200.0};
  ContactCoefficients c;
  c.k_n = 1000.0;
  NeighborList nl(0.2);
  nl.rebuild(s, box, c);
  CHECK_FALSE(nl.needs_rebuild(s));
  for (std::size_t i : {0u, 131u, 255u, 256u, 299u}) {
    CAPTURE(i);
    const double x0 = s.x[0][i];
    s.x[0][i] = x0 + 0.099;  // just under skin/2
    CHECK_FALSE(nl.needs_rebuild(s));
    s.x[0][i] = x0 + 0.101;  // just over
    CHECK(nl.needs_rebuild(s));
    s.x[0][i] = x0;
  }
}
