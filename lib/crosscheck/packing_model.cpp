// The packing overload's equations of motion (see packing_model.hpp). The contact law is
// dem/contact_law.cpp in continuous time, in the regime every network contact starts in:
//   r = x_j - x_i + shift, d = |r|, n = r / d, t = (-n_y, n_x), delta = R_i + R_j - d;
//   arms a = R - delta/2 (overlap_midpoint) or R (radius);
//   v_rel = v_j - v_i - (a_i w_i + a_j w_j) t,  v_n = v_rel . n,  v_t = v_rel . t;
//   f_n = f(delta) - c v_n (> 0: not clipped; f the normal law, k_n delta by default, and
//   c its dashpot at delta),  dxi/dt = v_t,  f_t = -k_t xi (sticking);
//   force on j: f_n n + f_t t (i gets the opposite), torques -a_i f_t on i, -a_j f_t on j.
// The engine advances xi by the rectangle rule xi += h v_t; here it is the exact ODE.
#include "crosscheck/packing_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "dem/contact_law_parts.hpp"
#include "dem/timestep.hpp"

namespace gsr::crosscheck {

const char* event_kind_name(EventKind k) {
  switch (k) {
    case EventKind::opening: return "opening";
    case EventKind::clipping: return "clipping";
    case EventKind::slip: return "slip";
    case EventKind::closing: return "closing";
  }
  return "?";
}

struct PackingModel::Geometry {
  double nx, ny, delta, arm_i, arm_j, vn, vt;
  double fn;  // f(delta) - c(delta) v_n, unclipped: the regimes clip (events)
};

namespace {

std::string pair_name(std::uint32_t i, std::uint32_t j) { return std::to_string(i) + "," + std::to_string(j); }

}  // namespace

PackingModel::PackingModel(const dem::EngineSnapshot& s, const dem::EngineParams& params, const PackingLoad& load)
    : params_(params), load_(load) {
  params_.validate();
  if (!params_.contact.clip_normal)
    throw Error::input("the packing cross-check supports the clipped normal force only",
                       {"", "contact.clip_normal", "false", "true"});
  if (params_.contact.coulomb != dem::CoulombNormal::total)
    throw Error::input("the packing cross-check supports the Coulomb cap on the total normal force only",
                       {"", "contact.coulomb", "elastic", "total"});
  // Its regime events (the cap, the slip's end) are written for a constant k_t.
  if (params_.contact.tangential_law != 0)
    throw Error::input("the packing cross-check supports the constant tangential stiffness only",
                       {"", "contact.tangential_law",
                        std::string(dem::part_name(dem::TangentialLaws{}, params_.contact.tangential_law)), "linear"});
  const std::size_t n = s.radius.size();
  if (n == 0 || s.fixed.size() != n || s.x[0].size() != n || s.y[0].size() != n || s.theta[0].size() != n)
    throw Error::input("packing snapshot arrays are empty or differ in length", {"", "snapshot", "", "one entry per disc"});
  if (!(load.ramp_time > 0.0) || !std::isfinite(load.ramp_time))
    throw Error::input("invalid ramp time", {"", "ramp_time", std::to_string(load.ramp_time), "> 0"});
  if (load.disc >= n || s.fixed[load.disc])
    throw Error::input("the load must act on a mobile disc", {"", "load.disc", std::to_string(load.disc), "a mobile disc"});

  const double inv_h = 1.0 / s.dt;
  x0_ = s.x[0];
  y0_ = s.y[0];
  radius_ = s.radius;
  ext_fx_ = s.external_fx.size() == n ? s.external_fx : std::vector<double>(n, 0.0);
  ext_fy_ = s.external_fy.size() == n ? s.external_fy : std::vector<double>(n, 0.0);
  mass_.resize(n);
  inertia_.resize(n);
  v0x_.assign(n, 0.0);
  v0y_.assign(n, 0.0);
  w0_.assign(n, 0.0);
  slot_.assign(n, -1);
  double weight = 0.0, m_light = 0.0, m_second = 0.0;
  r_min_ = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    // As dem/state.cpp: m = rho pi R^2, I = m R^2 / 2.
    mass_[i] = params_.density * dem::pi * radius_[i] * radius_[i];
    inertia_[i] = 0.5 * mass_[i] * radius_[i] * radius_[i];
    if (s.fixed[i]) {
      bottom_.push_back(static_cast<std::uint32_t>(i));
      continue;
    }
    slot_[i] = static_cast<std::int64_t>(mobile_.size());
    mobile_.push_back(static_cast<std::uint32_t>(i));
    v0x_[i] = s.x[1][i] * inv_h;
    v0y_[i] = s.y[1][i] * inv_h;
    w0_[i] = s.theta[1][i] * inv_h;
    weight += mass_[i] * params_.gravity;
    if (r_min_ == 0.0 || radius_[i] < r_min_) r_min_ = radius_[i];
    if (m_light == 0.0 || mass_[i] < m_light) {
      m_second = m_light;
      m_light = mass_[i];
    } else if (m_second == 0.0 || mass_[i] < m_second) {
      m_second = mass_[i];
    }
  }
  // Lightest pair: the two lightest mobile discs (against a fixed one it is m_light).
  const double m_eff_min = m_second > 0.0 ? m_light * m_second / (m_light + m_second) : m_light;
  time_scale_ = dem::undamped_contact_time(params_.contact.k_n, m_eff_min);
  length_scale_ = (weight > 0.0 ? weight / double(mobile_.size()) : 1.0) / params_.contact.k_n;

  neighbours_.resize(mobile_.size());
  disc_contacts_.resize(mobile_.size());
  for (const dem::ContactRecord& r : s.pairs) {
    if (r.i >= n || r.j >= n || r.i >= r.j)
      throw Error::input("snapshot pair index out of range", {"", "pairs", pair_name(r.i, r.j), "i < j < N"});
    if (s.fixed[r.i] && s.fixed[r.j]) continue;  // fixed-fixed pairs never interact
    if (!r.touching) {
      candidates_.push_back({r.i, r.j, r.shift});
      continue;
    }
    contacts_.push_back({r.i, r.j, r.shift, r.damping, r.xi});
    const auto c = static_cast<std::uint32_t>(contacts_.size() - 1);
    for (std::uint32_t d : {r.i, r.j})
      if (slot_[d] >= 0) disc_contacts_[slot_[d]].push_back(c);
    if (slot_[r.i] >= 0 && slot_[r.j] >= 0) {
      neighbours_[slot_[r.i]].push_back(static_cast<std::uint32_t>(slot_[r.j]));
      neighbours_[slot_[r.j]].push_back(static_cast<std::uint32_t>(slot_[r.i]));
    }
  }

  // Every event function must start strictly inside the regime.
  const std::vector<double> y = initial_state();
  std::vector<double> g(event_count());
  events(y.data(), g.data());
  for (std::size_t k = 0; k < g.size(); ++k)
    if (!(g[k] > 0.0)) {
      const EventSite e = event_site(k);
      throw Error::input(std::string("the packing starts at a contact-law event (") + event_kind_name(e.kind) +
                             "): the cross-check needs every contact sticking, pushing and overlapping",
                         {"", "pairs", pair_name(e.i, e.j), "a margin > 0"});
    }
  // A spring exactly on the cap (a contact the engine holds sliding) is a zero margin up
  // to rounding: refuse it too, the model only integrates sticking contacts.
  for (std::size_t c = 0; c < contacts_.size(); ++c)
    if (g[3 * c + 2] <= 1e-9 * params_.contact.mu * g[3 * c + 1])
      throw Error::input("a network contact sits at the Coulomb cap (sliding) at t = 0",
                         {"", "pairs", pair_name(contacts_[c].i, contacts_[c].j), "a sticking contact"});
}

std::vector<double> PackingModel::initial_state() const {
  std::vector<double> y(state_size(), 0.0);
  for (std::size_t k = 0; k < mobile_.size(); ++k) {
    const std::uint32_t d = mobile_[k];
    y[6 * k + 3] = v0x_[d];
    y[6 * k + 4] = v0y_[d];
    y[6 * k + 5] = w0_[d];
  }
  for (std::size_t c = 0; c < contacts_.size(); ++c) y[xi_index(c)] = contacts_[c].xi0;
  return y;
}

std::vector<double> PackingModel::component_scales() const {
  std::vector<double> s(state_size(), length_scale_);
  const double v = length_scale_ / time_scale_;
  for (std::size_t k = 0; k < mobile_.size(); ++k) {
    s[6 * k + 2] = length_scale_ / r_min_;
    s[6 * k + 3] = v;
    s[6 * k + 4] = v;
    s[6 * k + 5] = v / r_min_;
  }
  return s;
}

double PackingModel::position_x(std::uint32_t d, const double* y) const {
  return slot_[d] < 0 ? x0_[d] : x0_[d] + y[6 * slot_[d]];
}
double PackingModel::position_y(std::uint32_t d, const double* y) const {
  return slot_[d] < 0 ? y0_[d] : y0_[d] + y[6 * slot_[d] + 1];
}

PackingModel::Geometry PackingModel::geometry(const NetworkContact& c, const double* y) const {
  Geometry g;
  const dem::PairGeometry<double> pg =
      dem::pair_geometry(position_x(c.j, y) - position_x(c.i, y) + c.shift, position_y(c.j, y) - position_y(c.i, y),
                         radius_[c.i], radius_[c.j]);
  g.nx = pg.nx;
  g.ny = pg.ny;
  g.delta = pg.delta;
  const bool mid = params_.contact.lever == dem::LeverArm::overlap_midpoint;
  g.arm_i = dem::lever_arm(mid, radius_[c.i], g.delta);
  g.arm_j = dem::lever_arm(mid, radius_[c.j], g.delta);
  auto vel = [&](std::uint32_t disc, int comp) { return slot_[disc] < 0 ? 0.0 : y[6 * slot_[disc] + comp]; };
  const dem::ContactVelocity<double> v =
      dem::contact_velocity(g.nx, g.ny, g.arm_i, g.arm_j, vel(c.j, 3) - vel(c.i, 3), vel(c.j, 4) - vel(c.i, 4),
                            vel(c.i, 5), vel(c.j, 5));
  g.vn = v.vn;
  g.vt = v.vt;
  const double r_i = radius_[c.i], r_j = radius_[c.j];
  g.fn = dem::normal_force<false>(dem::elastic_normal_force(params_.contact, g.delta, r_i, r_j),
                                  dem::normal_dashpot(params_.contact, c.damping, g.delta, r_i, r_j), g.vn);
  return g;
}

PackingModel::Forces PackingModel::contact_forces(const double* y) const {
  const std::size_t n = radius_.size();
  Forces f;
  f.fx.assign(n, 0.0);
  f.fy.assign(n, 0.0);
  f.torque.assign(n, 0.0);
  f.f_n.resize(contacts_.size());
  f.f_t.resize(contacts_.size());
  f.spring.resize(contacts_.size());
  const double k_t = params_.contact.k_t;
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    const NetworkContact& p = contacts_[c];
    const Geometry g = geometry(p, y);
    const double fn = g.fn;
    const double spring = y[xi_index(c)] + spring_lead_ * g.vt;
    const double ft = -k_t * spring;
    dem::add_pair_force(dem::contact_force(fn, ft, g.nx, g.ny, g.arm_i, g.arm_j), p.i, p.j, f.fx, f.fy, f.torque);
    f.f_n[c] = fn;
    f.f_t[c] = ft;
    f.spring[c] = spring;
  }
  return f;
}

void PackingModel::rhs(double t, const double* y, double* dydt) const {
  const Forces f = contact_forces(y);
  const double load = load_.factor(t);
  for (std::size_t k = 0; k < mobile_.size(); ++k) {
    const std::uint32_t d = mobile_[k];
    double fx = f.fx[d] + ext_fx_[d], fy = f.fy[d] + ext_fy_[d];
    if (d == load_.disc) {
      fx += load * load_.fx;
      fy += load * load_.fy;
    }
    dydt[6 * k] = y[6 * k + 3];
    dydt[6 * k + 1] = y[6 * k + 4];
    dydt[6 * k + 2] = y[6 * k + 5];
    dydt[6 * k + 3] = fx / mass_[d];
    dydt[6 * k + 4] = fy / mass_[d] - params_.gravity;
    dydt[6 * k + 5] = f.torque[d] / inertia_[d];
  }
  for (std::size_t c = 0; c < contacts_.size(); ++c) dydt[xi_index(c)] = geometry(contacts_[c], y).vt;
}

PackingSample PackingModel::sample(double t, const double* y) const {
  PackingSample s;
  s.t = t;
  const std::size_t m = mobile_.size();
  for (auto* v : {&s.ux, &s.uy, &s.utheta, &s.vx, &s.vy, &s.omega}) v->resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    s.ux[k] = y[6 * k];
    s.uy[k] = y[6 * k + 1];
    s.utheta[k] = y[6 * k + 2];
    s.vx[k] = y[6 * k + 3];
    s.vy[k] = y[6 * k + 4];
    s.omega[k] = y[6 * k + 5];
  }
  const Forces f = contact_forces(y);
  for (std::uint32_t b : bottom_) {
    s.bottom_fx.push_back(f.fx[b]);
    s.bottom_fy.push_back(f.fy[b]);
  }
  std::vector<double> dydt(state_size());
  rhs(t, y, dydt.data());
  s.xi = f.spring;
  for (std::size_t c = 0; c < contacts_.size(); ++c) s.xi_rate.push_back(dydt[xi_index(c)]);
  for (std::size_t k = 0; k < m; ++k) {
    s.momentum_rate_x += mass_[mobile_[k]] * dydt[6 * k + 3];
    s.momentum_rate_y += mass_[mobile_[k]] * dydt[6 * k + 4];
  }
  return s;
}

void PackingModel::events(const double* y, double* g) const {
  const double k_t = params_.contact.k_t, mu = params_.contact.mu;
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    const Geometry q = geometry(contacts_[c], y);
    const double fn = q.fn;
    g[3 * c] = q.delta;
    g[3 * c + 1] = fn;
    g[3 * c + 2] = mu * fn - k_t * std::fabs(y[xi_index(c)] + spring_lead_ * q.vt);
  }
  const std::size_t base = 3 * contacts_.size();
  for (std::size_t k = 0; k < candidates_.size(); ++k) {
    const CandidatePair& p = candidates_[k];
    g[base + k] = -dem::pair_geometry(position_x(p.j, y) - position_x(p.i, y) + p.shift,
                                      position_y(p.j, y) - position_y(p.i, y), radius_[p.i], radius_[p.j])
                       .delta;  // the gap
  }
}

EventSite PackingModel::event_site(std::size_t k) const {
  const std::size_t base = 3 * contacts_.size();
  if (k < base) {
    static constexpr EventKind kinds[3] = {EventKind::opening, EventKind::clipping, EventKind::slip};
    return {kinds[k % 3], contacts_[k / 3].i, contacts_[k / 3].j};
  }
  return {EventKind::closing, candidates_[k - base].i, candidates_[k - base].j};
}

}  // namespace gsr::crosscheck
