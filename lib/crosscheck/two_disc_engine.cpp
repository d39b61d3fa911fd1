#include "crosscheck/two_disc_engine.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "dem/engine.hpp"

namespace gsr::crosscheck {

namespace {

// The engine's view of the pair in the regime names of the model. The engine has no
// "clipped" flag: a touching contact whose (clipped) normal force is 0 is that regime.
TrajectorySample engine_sample(const dem::Engine& e, double t) {
  TrajectorySample s;
  s.t = t;
  for (std::size_t d = 0; d < 2; ++d)
    s.disc[d] = {e.x(d), e.y(d), e.theta(d), e.vx(d), e.vy(d), e.omega(d)};
  s.delta = dem::pair_geometry(e.x(1) - e.x(0), e.y(1) - e.y(0), e.state().radius[0], e.state().radius[1]).delta;
  s.regime = Regime::apart;
  for (const dem::ContactRecord& c : e.pairs()) {
    if (!c.touching) continue;
    s.xi = c.xi;
    s.regime = c.sliding ? Regime::slip : Regime::stick;
  }
  for (const dem::Engine::ContactForceEntry& f : e.contact_forces()) {
    s.f_n = f.f_n;
    s.f_t = f.f_t;
  }
  if (s.regime != Regime::apart && s.f_n == 0.0) s.regime = Regime::clipped;
  return s;
}

}  // namespace

EngineTrajectory run_engine(const TwoDiscSetup& setup, const std::vector<double>& times,
                            double dt, double width, dem::Scheme scheme) {
  setup.validate();
  dem::Packing pk;
  pk.width = width;
  for (std::size_t d = 0; d < 2; ++d) {
    const DiscState& s = setup.disc[d];
    if (!(s.x >= 0.0 && s.x < width))
      throw Error::input("two-disc engine run: disc outside the periodic box",
                         {"", "disc[" + std::to_string(d) + "].x", std::to_string(s.x),
                          "in [0, " + std::to_string(width) + ")"});
    pk.add(setup.radius[d], s.x, s.y, false, s.vx, s.vy, s.omega, s.theta);
  }
  dem::EngineParams params;
  params.contact = setup.contact;
  params.density = setup.density;
  params.gravity = 0.0;
  params.dt = dt;
  params.scheme = scheme;
  dem::Engine engine(pk, params);  // validates dt (stability) and the width

  EngineTrajectory out;
  out.samples.reserve(times.size());
  std::uint64_t step = 0;
  for (double t : times) {
    const double n = std::round(t / dt);
    if (!(n >= double(step)) || std::fabs(n * dt - t) > 1e-9 * std::max(t, dt))
      throw Error::input("two-disc engine run: output times must be non-decreasing multiples of dt",
                         {"", "times", std::to_string(t), "a multiple of dt = " + std::to_string(dt)});
    engine.run(static_cast<std::size_t>(n) - step);
    step = static_cast<std::uint64_t>(n);
    TrajectorySample s = engine_sample(engine, t);
    // Positions are wrapped into the box at rebuilds: a jump of about a width is a wrap.
    if (!out.samples.empty())
      for (std::size_t d = 0; d < 2; ++d)
        if (std::fabs(s.disc[d].x - out.samples.back().disc[d].x) > 0.5 * width)
          throw Error::input("two-disc engine run: a disc crossed the periodic boundary",
                             {"", "width", std::to_string(width), "a wider box"});
    out.samples.push_back(s);
  }
  out.steps = step;
  // Start-up: the force at t0, and for Gear once more at the Taylor probe (engine.cpp).
  out.force_evaluations = step + (scheme == dem::Scheme::gear4 ? 2 : 1);
  return out;
}

}  // namespace gsr::crosscheck
