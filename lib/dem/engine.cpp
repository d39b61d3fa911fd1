#include "dem/engine.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "dem/timestep.hpp"

namespace gsr::dem {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

[[noreturn]] void bad_param(const std::string& key, double v, const std::string& expected) {
  throw Error::input("invalid engine parameter", {"", key, num(v), expected});
}

void check_width(const ParticleState& s, double width, double skin) {
  // The minimum image must be unique: a disc may not reach two images of another.
  double r_max = 0.0;
  for (double r : s.radius) r_max = std::max(r_max, r);
  if (!(width > 2.0 * (2.0 * r_max + skin)))
    throw Error::input("periodic width too small for the largest discs and the skin",
                       {"", "width", num(width), "> 2 (2 R_max + skin) = " +
                                                     num(2.0 * (2.0 * r_max + skin))});
}

}  // namespace

void EngineParams::validate() const {
  contact.validate();
  if (!(density > 0.0) || !std::isfinite(density)) bad_param("density", density, "> 0");
  if (!std::isfinite(gravity) || gravity < 0.0) bad_param("gravity", gravity, ">= 0");
  if (!(dt > 0.0) || !std::isfinite(dt)) bad_param("dt", dt, "> 0");
  if (!(skin > 0.0) || !std::isfinite(skin)) bad_param("skin", skin, "> 0");
  if (!(blowup_factor > 1.0)) bad_param("blowup_factor", blowup_factor, "> 1");
  if (energy_check_interval == 0)
    bad_param("energy_check_interval", 0.0, ">= 1");
  // The half-step velocity is v(t + h/2): its rectangle spring is already the midpoint
  // rule, and the trapezoid's mean of two of them is v(t), half a step late; a spring
  // force that lags its displacement drives the undamped tangential modes (measured: a
  // ci packing does not relax at t_c/10 ... t_c/50, docs/speed-accuracy.md).
  if (scheme == Scheme::velocity_verlet && verlet_velocity == VerletVelocity::half_step &&
      contact.tangential_spring == TangentialSpring::trapezoid)
    throw Error::input("the trapezoid tangential spring needs the velocity at the force evaluation",
                       {"", "contact.tangential_spring", "trapezoid",
                        "rectangle with velocity Verlet's half-step velocity (its midpoint rule)"});
}

void Engine::allocate_work() {
  const std::size_t n = state_.size();
  vx_.assign(n, 0.0);
  vy_.assign(n, 0.0);
  w_.assign(n, 0.0);
  fx_.assign(n, 0.0);
  fy_.assign(n, 0.0);
  tq_.assign(n, 0.0);
  ext_fx_.assign(n, 0.0);
  ext_fy_.assign(n, 0.0);
}

Engine::Engine(const Packing& pk, const EngineParams& params)
    : params_(params),
      nlist_(params.skin),
      integ_(params.scheme, params.verlet_velocity, params.dt),
      inv_h_(1.0 / params.dt) {
  params_.validate();
  const std::size_t n = pk.size();
  for (const auto* v : {&pk.x, &pk.y, &pk.theta, &pk.vx, &pk.vy, &pk.omega})
    if (v->size() != n)
      throw Error::input("packing arrays differ in length", {"", "packing", num(double(v->size())),
                                                              num(double(n)) + " entries"});
  if (pk.fixed.size() != n)
    throw Error::input("packing arrays differ in length", {"", "packing.fixed", "", "one entry per disc"});
  if (n == 0) throw Error::input("packing has no discs", {"", "packing", "0", ">= 1 disc"});
  if (!(pk.width > 0.0) || !std::isfinite(pk.width))
    throw Error::input("invalid periodic width", {"", "width", num(pk.width), "> 0"});
  box_.width = pk.width;

  const double h = params_.dt;
  state_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(pk.radius[i] > 0.0) || !std::isfinite(pk.radius[i]))
      throw Error::input("invalid disc radius", {"", "radius[" + std::to_string(i) + "]",
                                                  num(pk.radius[i]), "> 0"});
    for (double v : {pk.x[i], pk.y[i], pk.theta[i], pk.vx[i], pk.vy[i], pk.omega[i]})
      if (!std::isfinite(v))
        throw Error::input("non-finite position or velocity",
                           {"", "disc " + std::to_string(i), num(v), "a finite number"});
    state_.set_disc(i, pk.radius[i], params_.density, pk.fixed[i] != 0);
    const bool mobile = !state_.fixed[i];
    state_.x[0][i] = pk.x[i];
    state_.y[0][i] = pk.y[i];
    state_.theta[0][i] = pk.theta[i];
    state_.x[1][i] = mobile ? h * pk.vx[i] : 0.0;
    state_.y[1][i] = mobile ? h * pk.vy[i] : 0.0;
    state_.theta[1][i] = mobile ? h * pk.omega[i] : 0.0;
  }
  check_width(state_, box_.width, params_.skin);
  const double m_min = smallest_pair_mass(state_);
  if (std::isfinite(m_min))
    check_time_step(params_.contact, params_.scheme, params_.verlet_velocity, m_min,
                    largest_pair_mass(state_), params_.dt);
  allocate_work();
  nlist_.rebuild(state_, box_, params_.contact);

  // q2 from the force at t0 (the spring is not advanced: dt_inc = 0).
  Coordinate cx = coordinate(state_.x), cy = coordinate(state_.y), ct = coordinate(state_.theta);
  const std::uint8_t* fixed = state_.fixed.data();
  for (std::size_t i = 0; i < n; ++i) {
    vx_[i] = state_.x[1][i] * inv_h_;
    vy_[i] = state_.y[1][i] * inv_h_;
    w_[i] = state_.theta[1][i] * inv_h_;
  }
  evaluate_forces(state_.x[0].data(), state_.y[0].data(), 0.0);
  integ_.start_second(cx, fx_.data(), state_.inv_mass.data(), 0.0, fixed, n);
  integ_.start_second(cy, fy_.data(), state_.inv_mass.data(), -params_.gravity, fixed, n);
  integ_.start_second(ct, tq_.data(), state_.inv_inertia.data(), 0.0, fixed, n);

  // q3 from the force one step ahead on the Taylor expansion; the contact history and
  // the recorded forces of t0 are put back afterwards.
  if (params_.scheme == Scheme::gear4) {
    const std::vector<ContactRecord> saved = nlist_.pairs();
    const std::vector<double> f0x = fx_, f0y = fy_, t0 = tq_;
    const ContactEvents saved_events = events_;
    std::vector<double> px(n), py(n), pt(n);
    integ_.probe_state(cx, px.data(), vx_.data(), fixed, n);
    integ_.probe_state(cy, py.data(), vy_.data(), fixed, n);
    integ_.probe_state(ct, pt.data(), w_.data(), fixed, n);
    const double half_skin2 = 0.25 * params_.skin * params_.skin;
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = px[i] - state_.x[0][i], dy = py[i] - state_.y[0][i];
      if (dx * dx + dy * dy > half_skin2)
        throw Error::input("initial velocity moves a disc more than skin/2 in one step",
                           {"", "disc " + std::to_string(i), num(std::sqrt(dx * dx + dy * dy)),
                            "<= skin/2 = " + num(0.5 * params_.skin)});
    }
    evaluate_forces(px.data(), py.data(), h);
    integ_.start_third(cx, fx_.data(), state_.inv_mass.data(), 0.0, fixed, n);
    integ_.start_third(cy, fy_.data(), state_.inv_mass.data(), -params_.gravity, fixed, n);
    integ_.start_third(ct, tq_.data(), state_.inv_inertia.data(), 0.0, fixed, n);
    nlist_.pairs() = saved;
    fx_ = f0x;
    fy_ = f0y;
    tq_ = t0;
    events_ = saved_events;
    touching_ = events_.touching;
    sliding_ = events_.sliding;
  }
  events_.made = events_.broken = 0;

  // Energy reference for blow-up detection: kinetic + gravitational above the lowest disc
  // bottom + elastic energy of the initial contacts, with a floor for a system at rest.
  double y_low = 0.0, r_min = 0.0, k_max = params_.contact.k_n;
  for (std::size_t i = 0; i < n; ++i) {
    const double b = state_.y[0][i] - state_.radius[i];
    if (i == 0 || b < y_low) y_low = b;
    if (i == 0 || state_.radius[i] < r_min) r_min = state_.radius[i];
  }
  double e = kinetic_energy();
  for (std::size_t i = 0; i < n; ++i)
    if (!state_.fixed[i]) e += state_.mass[i] * params_.gravity * (state_.y[0][i] - y_low);
  for (const ContactRecord& c : nlist_.pairs()) {
    if (!c.touching) continue;
    const double delta = pair_geometry(state_.x[0][c.j] - state_.x[0][c.i] + c.shift,
                                       state_.y[0][c.j] - state_.y[0][c.i], state_.radius[c.i], state_.radius[c.j])
                             .delta;
    e += elastic_energy(params_.contact, delta, state_.radius[c.i], state_.radius[c.j]);
  }
  energy_reference_ = std::max(e, 1e-6 * k_max * r_min * r_min);
}

Engine::Engine(const EngineSnapshot& s, const EngineParams& params, TimeStepCheck check)
    : params_(params),
      nlist_(params.skin),
      integ_(params.scheme, params.verlet_velocity, params.dt),
      inv_h_(1.0 / params.dt) {
  params_.validate();
  if (s.dt != params_.dt)
    throw Error::input("snapshot was taken with another time step",
                       {"", "dt", num(params_.dt), num(s.dt)});
  if (s.scheme != params_.scheme)
    throw Error::input("snapshot was taken with another integration scheme", {"", "scheme", "", "the scheme of the snapshot"});
  const std::size_t n = s.radius.size();
  auto need = [&](std::size_t size, const char* what) {
    if (size != n)
      throw Error::input("snapshot arrays differ in length",
                         {"", what, num(double(size)), num(double(n)) + " entries"});
  };
  need(s.fixed.size(), "fixed");
  for (int k = 0; k < 4; ++k) {
    need(s.x[k].size(), "x");
    need(s.y[k].size(), "y");
    need(s.theta[k].size(), "theta");
  }
  for (const auto* v : {&s.fx, &s.fy, &s.torque, &s.external_fx, &s.external_fy, &s.x_ref,
                        &s.y_ref})
    need(v->size(), "forces or reference positions");
  for (const ContactRecord& c : s.pairs)
    if (!(c.i < c.j && c.j < n))
      throw Error::input("snapshot pair index out of range",
                         {"", "pairs", std::to_string(c.i) + "," + std::to_string(c.j), ""});
  for (std::size_t i = 0; i < n; ++i)
    if (s.fixed[i])
      for (int k = 1; k < 4; ++k)
        if (s.x[k][i] != 0.0 || s.y[k][i] != 0.0 || s.theta[k][i] != 0.0)
          throw Error::input("snapshot has a moving fixed disc",
                             {"", "disc " + std::to_string(i), "", "zero derivatives"});
  box_.width = s.width;
  state_.resize(n);
  for (std::size_t i = 0; i < n; ++i) state_.set_disc(i, s.radius[i], params_.density, s.fixed[i] != 0);
  check_width(state_, box_.width, params_.skin);
  if (check == TimeStepCheck::enforce)
    check_time_step(params_.contact, params_.scheme, params_.verlet_velocity, smallest_pair_mass(state_),
                    largest_pair_mass(state_), params_.dt);
  state_.x = s.x;
  state_.y = s.y;
  state_.theta = s.theta;
  allocate_work();
  fx_ = s.fx;
  fy_ = s.fy;
  tq_ = s.torque;
  ext_fx_ = s.external_fx;
  ext_fy_ = s.external_fy;
  nlist_.restore(s.pairs, s.x_ref, s.y_ref, s.rebuilds);
  // The damping coefficient is a function of the params: recompute it, do not trust it.
  // The rectangle law keeps no v_t(t): a state of the trapezoid law loses it.
  const bool keeps_vt = params_.contact.tangential_spring == TangentialSpring::trapezoid;
  for (ContactRecord& c : nlist_.pairs()) {
    c.damping = damping_coefficient(
        params_.contact,
        effective_mass(state_.mass[c.i], state_.fixed[c.i], state_.mass[c.j], state_.fixed[c.j]));
    if (!keeps_vt) c.vt_previous = 0.0;
  }
  step_ = s.step;
  energy_reference_ = s.energy_reference;
  events_.made = s.contacts_made;
  events_.broken = s.contacts_broken;
  touching_ = s.touching;
  sliding_ = s.sliding;
}

EngineSnapshot Engine::snapshot() const {
  EngineSnapshot s;
  s.step = step_;
  s.dt = params_.dt;
  s.width = box_.width;
  s.scheme = params_.scheme;
  s.radius = state_.radius;
  s.fixed = state_.fixed;
  s.x = state_.x;
  s.y = state_.y;
  s.theta = state_.theta;
  s.fx = fx_;
  s.fy = fy_;
  s.torque = tq_;
  s.external_fx = ext_fx_;
  s.external_fy = ext_fy_;
  s.pairs = nlist_.pairs();
  s.x_ref = nlist_.x_ref();
  s.y_ref = nlist_.y_ref();
  s.rebuilds = nlist_.rebuild_count();
  s.energy_reference = energy_reference_;
  s.contacts_made = events_.made;
  s.contacts_broken = events_.broken;
  s.touching = touching_;
  s.sliding = sliding_;
  return s;
}

void Engine::evaluate_forces(const double* x, const double* y, double dt_inc) {
  std::copy(ext_fx_.begin(), ext_fx_.end(), fx_.begin());
  std::copy(ext_fy_.begin(), ext_fy_.end(), fy_.begin());
  std::fill(tq_.begin(), tq_.end(), 0.0);
  const ContactArrays a{x,          y,          vx_.data(), vy_.data(), w_.data(),
                        state_.radius.data(), fx_.data(), fy_.data(), tq_.data()};
  accumulate_contact_forces(params_.contact, nlist_.pairs(), a, dt_inc, events_);
  touching_ = events_.touching;
  sliding_ = events_.sliding;
}

std::array<Engine::Axis, 3> Engine::axes() {
  return {{{coordinate(state_.x), vx_.data(), fx_.data(), state_.inv_mass.data(), 0.0},
           {coordinate(state_.y), vy_.data(), fy_.data(), state_.inv_mass.data(), -params_.gravity},
           {coordinate(state_.theta), w_.data(), tq_.data(), state_.inv_inertia.data(), 0.0}}};
}

void Engine::predict_all() {
  for (const Axis& a : axes()) integ_.predict(a.q, a.v, state_.fixed.data(), state_.size());
}

void Engine::forces_at_prediction() {
  // Keep the candidate pairs valid, then the forces at the predicted state; the springs
  // advance by h.
  if (nlist_.needs_rebuild(state_)) nlist_.rebuild(state_, box_, params_.contact);
  evaluate_forces(state_.x[0].data(), state_.y[0].data(), params_.dt);
}

void Engine::correct_all() {
  for (const Axis& a : axes())
    integ_.correct(a.q, a.f, a.inv_m, a.a_const, state_.mobile.data(), state_.size());
}

void Engine::correct_predict_all() {
  for (const Axis& a : axes())
    integ_.correct_predict(a.q, a.v, a.f, a.inv_m, a.a_const, state_.mobile.data(), state_.size());
}

void Engine::step() { run(1); }

// A step is predict -> forces at the predicted state -> correct. Inside one run the
// correct of a step and the predict of the next go together (correct_predict: the same
// bits, less memory traffic); the state is whole (corrected) at every health check and
// when run() returns.
void Engine::run(std::size_t steps) {
  if (steps == 0) return;
  predict_all();
  for (std::size_t k = 0; k < steps; ++k) {
    forces_at_prediction();
    ++step_;
    const bool last = k + 1 == steps;
    const bool health = step_ % params_.energy_check_interval == 0;
    if (!last && !health) {
      correct_predict_all();
      continue;
    }
    correct_all();
    if (health) check_health();
    if (!last) predict_all();
  }
}

void Engine::check_health() const {
  const std::size_t n = state_.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(state_.x[0][i]) || !std::isfinite(state_.y[0][i]) ||
        !std::isfinite(state_.x[1][i]) || !std::isfinite(state_.y[1][i]) ||
        !std::isfinite(state_.theta[1][i]))
      throw Error::internal("blow-up: non-finite position or velocity at step " +
                                std::to_string(step_) + " (time step too large?)",
                            {"", "disc " + std::to_string(i), "", ""});
  }
  const double ke = kinetic_energy();
  if (ke > params_.blowup_factor * energy_reference_)
    throw Error::internal("blow-up: kinetic energy " + num(ke) + " at step " +
                              std::to_string(step_) + " exceeds " + num(params_.blowup_factor) +
                              " x the energy reference " + num(energy_reference_),
                          {"", "kinetic energy", num(ke),
                           "<= " + num(params_.blowup_factor * energy_reference_)});
}

Vec2 Engine::total_force_on_fixed() const {
  Vec2 f;
  for (std::size_t i = 0; i < state_.size(); ++i)
    if (state_.fixed[i]) {
      f.x += fx_[i];
      f.y += fy_[i];
    }
  return f;
}

Vec2 Engine::total_external_force() const {
  Vec2 f;
  for (std::size_t i = 0; i < ext_fx_.size(); ++i) {
    f.x += ext_fx_[i];
    f.y += ext_fy_[i];
  }
  return f;
}

double Engine::total_weight() const {
  double w = 0.0;
  for (std::size_t i = 0; i < state_.size(); ++i)
    if (!state_.fixed[i]) w += state_.mass[i] * params_.gravity;
  return w;
}

double Engine::translational_kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < state_.size(); ++i) {
    const double vx = state_.x[1][i] * inv_h_, vy = state_.y[1][i] * inv_h_;
    e += 0.5 * state_.mass[i] * (vx * vx + vy * vy);
  }
  return e;
}

double Engine::rotational_kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < state_.size(); ++i) {
    const double w = state_.theta[1][i] * inv_h_;
    e += 0.5 * state_.inertia[i] * w * w;
  }
  return e;
}

ContactChanges Engine::take_contact_changes() {
  ContactChanges c{events_.made, events_.broken};
  events_.made = events_.broken = 0;
  return c;
}

std::vector<std::uint32_t> Engine::contacts_per_disc() const {
  std::vector<std::uint32_t> z(state_.size(), 0);
  for (const ContactRecord& c : nlist_.pairs())
    if (c.touching) {
      ++z[c.i];
      ++z[c.j];
    }
  return z;
}

std::vector<Engine::ContactForceEntry> Engine::contact_forces() const {
  std::vector<ContactForceEntry> out;
  const auto& x = state_.x[0];
  const auto& y = state_.y[0];
  for (const ContactRecord& c : nlist_.pairs()) {
    if (!c.touching) continue;
    const PairGeometry<double> g =
        pair_geometry(x[c.j] - x[c.i] + c.shift, y[c.j] - y[c.i], state_.radius[c.i], state_.radius[c.j]);
    if (g.delta < 0.0) continue;  // opened since the last force evaluation
    ContactRecord copy = c;       // dt_inc = 0: the spring is read, not advanced
    const ContactForce f = evaluate_contact(
        params_.contact, g.nx, g.ny, g.delta, state_.radius[c.i], state_.radius[c.j],
        (state_.x[1][c.j] - state_.x[1][c.i]) * inv_h_, (state_.y[1][c.j] - state_.y[1][c.i]) * inv_h_,
        state_.theta[1][c.i] * inv_h_, state_.theta[1][c.j] * inv_h_, 0.0, copy);
    out.push_back({c.i, c.j, c.shift, f.f_n, f.f_t});
  }
  return out;
}

void Engine::set_external_force(std::size_t i, double fx, double fy) {
  if (i >= state_.size())
    throw Error::input("external force on a disc that does not exist",
                       {"", "disc", std::to_string(i), "< " + std::to_string(state_.size())});
  double y_lo = 0.0, y_hi = 0.0, r_max = 0.0;
  for (std::size_t k = 0; k < state_.size(); ++k) {
    if (k == 0 || state_.y[0][k] < y_lo) y_lo = state_.y[0][k];
    if (k == 0 || state_.y[0][k] > y_hi) y_hi = state_.y[0][k];
    r_max = std::max(r_max, state_.radius[k]);
  }
  // Only the growth of this disc's force raises it, so a force ramped up in many calls
  // raises the reference once in all (by |F_final| times the height), not once per call.
  const double before = std::sqrt(ext_fx_[i] * ext_fx_[i] + ext_fy_[i] * ext_fy_[i]);
  const double growth = std::sqrt(fx * fx + fy * fy) - before;
  if (growth > 0.0) energy_reference_ += growth * (y_hi - y_lo + 2.0 * r_max);
  ext_fx_[i] = fx;
  ext_fy_[i] = fy;
}

}  // namespace gsr::dem
