#include "prep/grain_by_grain.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/params.hpp"
#include "dem/retime.hpp"
#include "prep/bottom_line.hpp"
#include "prep/held_pile.hpp"
#include "prep/model.hpp"
#include "prep/placement.hpp"

namespace gsr::prep {

double landing_height(const std::vector<double>& xs, const std::vector<double>& ys,
                      const std::vector<double>& radii, double width, double r, double x) {
  double best = -1e300;
  for (std::size_t k = 0; k < radii.size(); ++k) {
    double dx = x - xs[k];
    dx -= width * std::floor(dx / width + 0.5);  // minimum image
    const double reach = r + radii[k];
    if (std::fabs(dx) >= reach) continue;
    best = std::max(best, ys[k] + std::sqrt(reach * reach - dx * dx));
  }
  return best;
}

double landing_height(const dem::Engine& engine, double r, double x) {
  const dem::ParticleState& s = engine.state();
  return landing_height(s.x[0], s.y[0], s.radius, engine.width(), r, x);
}

void add_disc_at_rest(dem::EngineSnapshot& s, const dem::EngineParams& params, double r, double x, double y) {
  const double h = params.dt;
  s.radius.push_back(r);
  s.fixed.push_back(0);
  for (auto* d : {&s.x, &s.y, &s.theta})
    for (auto& order : *d) order.push_back(0.0);
  s.x[0].back() = x;
  s.y[0].back() = y;
  s.y[2].back() = -0.5 * h * h * params.gravity;  // free fall: a = -g
  for (auto* v : {&s.fx, &s.fy, &s.torque, &s.external_fx, &s.external_fy}) v->push_back(0.0);
  // A reference position one skin away forces a neighbour-list rebuild at the next step.
  s.x_ref.push_back(x + params.skin);
  s.y_ref.push_back(y);
  // The blow-up guard's energy scale grows with the potential energy brought in.
  const double mass = params.density * dem::pi * r * r;
  s.energy_reference += mass * params.gravity * std::max(y + r, 0.0);
}

dem::Engine with_disc_added(const dem::Engine& engine, const dem::EngineParams& params, double r,
                            double x, double y) {
  dem::EngineSnapshot s = engine.snapshot();
  add_disc_at_rest(s, params, r, x, y);
  return dem::Engine(s, params);
}

namespace {

std::string scheme_name(dem::Scheme s) { return s == dem::Scheme::gear4 ? "gear4" : "velocity-verlet"; }

// A state these parameters can have made: its grains placed, its held flags as the hold
// says, and the bottom line, period, step and scheme they give; else bad input naming what.
void check_resumable(const DepositionState& s, const PrepareParams& params, const dem::Packing& bottom,
                     const dem::EngineParams& deposition) {
  const auto refuse = [](const std::string& what, const std::string& key, const std::string& value,
                         const std::string& expected) {
    throw Error::input("a deposition state these parameters cannot have made: " + what,
                       {.key = key, .value = value, .expected = expected});
  };
  const dem::EngineSnapshot& e = s.pile.pile;
  if (s.placed < 1 || s.placed > params.grains.count)
    refuse("grains placed", "attribute 'placed'", std::to_string(s.placed),
           "1 to grains.count = " + std::to_string(params.grains.count));
  if (s.pile.held.empty() != !params.grain_by_grain->hold)
    refuse("held grains", "dataset 'held/flags'", s.pile.held.empty() ? "absent" : "present",
           params.grain_by_grain->hold ? "present (grain_by_grain.hold)" : "absent (no grain_by_grain.hold)");
  if (e.width != bottom.width)
    refuse("the period", "dataset 'engine/scalars' element 1", params::format_number(e.width),
           params::format_number(bottom.width));
  if (e.dt != deposition.dt)
    refuse("the time step", "dataset 'engine/scalars' element 0", params::format_number(e.dt),
           params::format_number(deposition.dt));
  if (e.scheme != deposition.scheme)
    refuse("the integration scheme", "dataset 'engine/scheme'", scheme_name(e.scheme), scheme_name(deposition.scheme));
  std::size_t k = 0;  // the bottom line's discs, fixed, in its order, where it put them
  const std::string line = "the bottom line these parameters draw (" + std::to_string(bottom.size()) + " fixed discs)";
  for (std::size_t i = 0; i < e.radius.size() && k <= bottom.size(); ++i) {
    if (!e.fixed[i]) continue;
    const auto element = [&](const char* dataset, double value) {
      refuse("the bottom line", std::string("dataset '") + dataset + "' element " + std::to_string(i),
             params::format_number(value), line);
    };
    if (k == bottom.size()) element("engine/fixed", 1.0);
    if (e.radius[i] != bottom.radius[k]) element("engine/radius", e.radius[i]);
    if (e.x[0][i] != bottom.x[k]) element("engine/x", e.x[0][i]);
    if (e.y[0][i] != bottom.y[k]) element("engine/y", e.y[0][i]);
    ++k;
  }
  if (k != bottom.size())
    refuse("the bottom line", "dataset 'engine/fixed'", std::to_string(k) + " fixed discs",
           std::to_string(bottom.size()));
}

}  // namespace

GrainByGrainResult grain_by_grain(const PrepareParams& params, std::int64_t sample,
                                  const std::function<void(std::int64_t, std::uint64_t)>& progress,
                                  const DepositionCheckpoints& checkpoints) {
  const GrainsParams& g = params.grains;
  const GrainByGrainParams& gg = params.grain_by_grain.value();
  RandomStream bottom_rng = sample_stream(params, sample, "bottom");
  RandomStream radii_rng = sample_stream(params, sample, "radii");
  RandomStream position_rng = sample_stream(params, sample, "positions");

  dem::Packing start = bottom_line(target_width(g, params.box), g, bottom_rng);
  std::vector<double> radii(static_cast<std::size_t>(g.count));
  for (double& r : radii) r = draw_radius(g, radii_rng);
  // The stiffness is set by the final pile (P = weight of all N grains / W), from the start.
  dem::Packing all = start;
  for (double r : radii) all.add(r, 0.0, 0.0, false);
  const dem::EngineParams model = engine_params(g, params.contact, params.integrator, all);
  // The deposition's own integrator (grain_by_grain.integrator), if it has one.
  IntegratorParams deposition_integrator = params.integrator;
  std::int64_t steps_between_grains = gg.steps_between_grains;
  if (gg.integrator) {
    deposition_integrator.scheme = gg.integrator->scheme;
    deposition_integrator.steps_per_contact_time = gg.integrator->steps_per_contact_time;
    steps_between_grains = gg.integrator->steps_between_grains;
  }
  const dem::EngineParams deposition = engine_params(g, params.contact, deposition_integrator, all);
  // The deposit is handed on in the workflow's integrator.
  const auto handed_on = [&](dem::EngineSnapshot s) {
    return gg.integrator ? dem::retimed(std::move(s), model.dt, model.scheme) : s;
  };

  // Where each grain goes (grain_by_grain.placement, prep/placement.hpp).
  const bool on_surface_grain = gg.placement == "surface-contact";
  const auto spot_for = [&](double r) {
    return [&, r](const PileView& pile) {
      return on_surface_grain ? surface_contact_spot(pile, r, g.r_min, position_rng) : drop_spot(pile, r, position_rng);
    };
  };
  const DepositionState* resumed = checkpoints.resume_from;
  if (resumed) check_resumable(*resumed, params, start, deposition);
  std::uint64_t disc_steps = 0;
  std::int64_t placed = 1;
  if (resumed) {
    position_rng = RandomStream::from_state(resumed->positions);
    disc_steps = resumed->disc_steps;
    placed = resumed->placed;
  } else {  // first grain: on the bottom line; then on the pile
    const Spot first = spot_for(radii[0])({start.x, start.y, start.radius, start.width});
    start.add(radii[0], first.x, first.y, false);
  }
  // After a grain is placed: the checkpoint, if one is due.
  const auto checkpoint = [&](std::int64_t now_placed, const auto& pile_state) {
    if (!checkpoints.due || !checkpoints.due()) return;
    checkpoints.save({now_placed, disc_steps, position_rng.state(), pile_state()});
  };

  // Every mobile disc of the engine touches something (held discs are fixed in it).
  const auto all_touch = [](const dem::Engine& e) {
    const auto z = e.contacts_per_disc();
    for (std::size_t i = 0; i < z.size(); ++i)
      if (!e.state().fixed[i] && z[i] == 0) return false;
    return true;
  };
  // engine_for(run): the engine that makes the run-th run of one wait (0, 1, ...).
  const auto settle_onto_pile = [&](const std::function<dem::Engine&(std::uint64_t)>& engine_for, std::int64_t placed) {
    std::uint64_t waited = 0;
    for (std::uint64_t run = 0;; ++run) {
      dem::Engine& e = engine_for(run);
      if (run > 0 && all_touch(e)) return;
      if (waited > static_cast<std::uint64_t>(gg.max_steps_per_grain))
        throw Error::internal("grain-by-grain: some grain still has no contact " + std::to_string(waited) +
                                  " steps after grain " + std::to_string(placed) + " was placed",
                              {.key = "grain_by_grain.max_steps_per_grain",
                               .value = std::to_string(gg.max_steps_per_grain)});
      e.run(static_cast<std::size_t>(steps_between_grains));
      waited += static_cast<std::uint64_t>(steps_between_grains);
      disc_steps += e.size() * static_cast<std::uint64_t>(steps_between_grains);
    }
  };

  if (gg.hold) {  // buried grains held at rest (held_pile.hpp)
    const double d_max = 2.0 * g.r_min * g.r_max_over_r_min;
    HeldPile pile = resumed ? HeldPile(resumed->pile, *gg.hold, deposition, d_max)
                            : HeldPile(dem::Engine(start, deposition).snapshot(), *gg.hold, deposition, d_max);
    // With an active region held grains lie at the surface, where an active grain may roll
    // beyond the boundary in a long wait: the boundary follows it when it has moved half its reach.
    const auto held_engine = [&](std::uint64_t run) -> dem::Engine& {
      if (run > 0 && gg.hold->active_region && pile.boundary_outrun()) pile.refresh_boundary();
      return pile.engine();
    };
    for (std::int64_t k = placed; k < g.count; ++k) {
      settle_onto_pile(held_engine, k);
      if (progress) progress(k, pile.engine().step_count());
      pile.add_disc(radii[static_cast<std::size_t>(k)], spot_for(radii[static_cast<std::size_t>(k)]));
      checkpoint(k + 1, [&] { return pile.state(); });
    }
    settle_onto_pile(held_engine, g.count);
    if (progress) progress(g.count, pile.engine().step_count());
    const std::size_t held = pile.held_count();
    const std::uint64_t releases = pile.releases(), wakes = pile.wakes();
    dem::EngineSnapshot all = pile.release();
    const std::uint64_t steps = all.step;
    return {handed_on(std::move(all)), model, steps, disc_steps, held, releases, wakes};
  }

  dem::Engine engine = resumed ? dem::Engine(resumed->pile.pile, deposition) : dem::Engine(start, deposition);
  const auto whole_engine = [&](std::uint64_t) -> dem::Engine& { return engine; };
  for (std::int64_t k = placed; k < g.count; ++k) {
    settle_onto_pile(whole_engine, k);
    if (progress) progress(k, engine.step_count());
    const double r = radii[static_cast<std::size_t>(k)];
    const dem::ParticleState& now = engine.state();
    const Spot spot = spot_for(r)({now.x[0], now.y[0], now.radius, engine.width()});
    engine = with_disc_added(engine, deposition, r, spot.x, spot.y);
    checkpoint(k + 1, [&] { return HeldPileState{engine.snapshot(), {}, {}, 0, 0}; });
  }
  settle_onto_pile(whole_engine, g.count);
  if (progress) progress(g.count, engine.step_count());
  return {handed_on(engine.snapshot()), model, engine.step_count(), disc_steps, 0, 0};
}

}  // namespace gsr::prep
