#include "crosscheck/packing_engine.hpp"

#include <cmath>
#include <ctime>
#include <string>

#include "core/error.hpp"
#include "dem/engine.hpp"
#include "dem/retime.hpp"
#include "dem/timestep.hpp"

namespace gsr::crosscheck {

namespace {

PackingSample engine_sample(const dem::Engine& e, const PackingModel& m, const dem::EngineSnapshot& start, double t) {
  PackingSample s;
  s.t = t;
  const double w = e.width();
  const double h = e.params().dt;
  for (std::uint32_t d : m.mobile()) {
    double dx = e.x(d) - start.x[0][d];
    dx -= w * std::round(dx / w);  // positions are wrapped into the box at rebuilds
    s.ux.push_back(dx);
    s.uy.push_back(e.y(d) - start.y[0][d]);
    s.utheta.push_back(e.theta(d) - start.theta[0][d]);
    s.vx.push_back(e.vx(d));
    s.vy.push_back(e.vy(d));
    s.omega.push_back(e.omega(d));
    // q2 = h^2 a / 2 with a from the force of the step's evaluation.
    s.momentum_rate_x += m.mass(d) * 2.0 * e.state().x[2][d] / (h * h);
    s.momentum_rate_y += m.mass(d) * 2.0 * e.state().y[2][d] / (h * h);
  }
  // Contact forces at the corrected state (Engine::contact_forces reads, never advances,
  // the springs), summed on each fixed disc.
  std::vector<double> fx(e.size(), 0.0), fy(e.size(), 0.0);
  for (const dem::Engine::ContactForceEntry& c : e.contact_forces()) {
    const dem::PairGeometry<double> g =
        dem::pair_geometry(e.x(c.j) - e.x(c.i) + c.shift, e.y(c.j) - e.y(c.i), e.state().radius[c.i], e.state().radius[c.j]);
    const double on_j_x = c.f_n * g.nx - c.f_t * g.ny, on_j_y = c.f_n * g.ny + c.f_t * g.nx;
    fx[c.j] += on_j_x;
    fy[c.j] += on_j_y;
    fx[c.i] -= on_j_x;
    fy[c.i] -= on_j_y;
  }
  for (std::uint32_t b : m.bottom()) {
    s.bottom_fx.push_back(fx[b]);
    s.bottom_fy.push_back(fy[b]);
  }
  // The springs of the model's network contacts (both lists in (i, j) order); a contact
  // the engine no longer has counts as 0 (it would be an event anyway).
  const auto& pairs = e.pairs();
  std::size_t p = 0;
  for (const NetworkContact& c : m.contacts()) {
    while (p < pairs.size() && (pairs[p].i < c.i || (pairs[p].i == c.i && pairs[p].j < c.j))) ++p;
    const bool found = p < pairs.size() && pairs[p].i == c.i && pairs[p].j == c.j && pairs[p].touching;
    s.xi.push_back(found ? pairs[p].xi : 0.0);
  }
  return s;
}

}  // namespace

double contact_time(const dem::EngineSnapshot& snapshot, const dem::EngineParams& params) {
  return dem::undamped_contact_time(params.contact.k_n, dem::smallest_pair_mass(dem::disc_properties(snapshot, params.density)));
}

PackingEngineRun run_packing_engine(const PackingModel& model, const dem::EngineSnapshot& snapshot, double dt,
                                    dem::Scheme scheme, const std::vector<double>& times,
                                    dem::TangentialSpring spring) {
  dem::EngineParams params = model.params();
  params.dt = dt;
  params.scheme = scheme;
  params.contact.tangential_spring = spring;
  params.validate();
  // The restored engine refuses a dt above the stability limit (Engine's snapshot path).
  const dem::EngineSnapshot start = dem::retimed(snapshot, dt, scheme);
  dem::Engine engine(start, params);
  engine.take_contact_changes();

  PackingEngineRun out;
  for (const dem::ContactRecord& c : start.pairs) out.sliding_at_start += (c.touching && c.sliding) ? 1 : 0;
  const PackingLoad& load = model.load();
  const double base_fx = start.external_fx[load.disc], base_fy = start.external_fy[load.disc];
  std::uint64_t step = 0;
  std::clock_t cpu = 0;
  for (double t : times) {
    const double n = std::round(t / dt);
    if (!(n >= double(step)) || std::fabs(n * dt - t) > 1e-9 * std::max(t, dt))
      throw Error::input("packing engine run: output times must be non-decreasing multiples of dt",
                         {"", "times", std::to_string(t), "a multiple of dt = " + std::to_string(dt)});
    const std::clock_t c0 = std::clock();
    for (; double(step) < n; ++step) {
      // The step from t_k to t_{k+1} evaluates its forces at the predicted state at t_{k+1}.
      const double f = load.factor(double(step + 1) * dt);
      engine.set_external_force(load.disc, base_fx + f * load.fx, base_fy + f * load.fy);
      engine.step();
      out.sliding_contact_steps += engine.sliding_contacts();
    }
    cpu += std::clock() - c0;
    out.samples.push_back(engine_sample(engine, model, start, t));
  }
  const dem::ContactChanges changes = engine.take_contact_changes();
  out.contacts_made = changes.made;
  out.contacts_broken = changes.broken;
  out.steps = step;
  out.force_evaluations = step;
  out.cpu_seconds = double(cpu) / CLOCKS_PER_SEC;
  return out;
}

}  // namespace gsr::crosscheck
