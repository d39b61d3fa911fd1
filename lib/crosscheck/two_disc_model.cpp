// The two-disc contact law per regime (see two_disc_model.hpp for the law itself).
//
// The regime changes, and why each event function is what it is:
//   apart -> contact   delta rises through 0. The dashpot acts at once: f_n = -c v_n > 0
//                      for an approaching pair (stick, xi = 0; where f_n vanishes at
//                      the touch it grows at once, stick too), else clipped.
//   stick/slip -> clipped   k_n delta - c v_n falls through 0 (the unloading dashpot
//                      cancels the spring before delta = 0). The cap mu f_n is then 0, so
//                      the engine truncates the spring to 0: no force at all.
//   clipped -> apart   delta falls through 0 (the discs fly apart freely meanwhile).
//   clipped -> stick   k_n delta - c v_n rises through 0 (xi = 0).
//   stick -> slip      |k_t xi| reaches mu f_n: mu f_n - s k_t xi falls through 0.
//   slip -> stick      while sliding |xi| = mu f_n / k_t. The engine's step adds v_t h to the
//                      spring and sticks again when the result is inside the cap, i.e.
//                      (h -> 0) when s v_t < mu f_n' / k_t: the free spring would grow more
//                      slowly than the cap. This is not just "v_t changes sign": an unloading
//                      contact (f_n' < 0) keeps sliding after v_t has reversed, until
//                      s v_t = mu f_n' / k_t. The event is s v_t - mu f_n' / k_t falling
//                      through 0; f_n' comes from the equations of motion (normal_force_rate).
// Hysteresis: a stick phase entered from slip starts with its spring exactly on the cap,
// so its stick -> slip event function starts at a double zero (value and slope 0) and
// rounding alone can make it dip below 0 at once: a false re-slip. The stick events
// therefore use the cap mu (1 + 1e-9) f_n; the spring may exceed the true cap by that
// much before sliding starts, a force error far below the reference's tolerances.
// A regime entered with the cap already reached (zero margin, e.g. clipped -> stick with
// f_n = 0) goes straight on to slip if the margin would shrink.
#include "crosscheck/two_disc_model.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "dem/contact_law_parts.hpp"
#include "dem/state.hpp"

namespace gsr::crosscheck {

namespace {

void require_finite(double v, const std::string& key) {
  if (!std::isfinite(v))
    throw Error::input("non-finite two-disc initial condition", {"", key, std::to_string(v), "a finite number"});
}

}  // namespace

void TwoDiscSetup::validate() const {
  contact.validate();
  if (!contact.clip_normal)
    throw Error::input("the two-disc cross-check supports the clipped normal force only",
                       {"", "contact.clip_normal", "false", "true"});
  if (contact.coulomb != dem::CoulombNormal::total)
    throw Error::input("the two-disc cross-check supports the Coulomb cap on the total normal force only",
                       {"", "contact.coulomb", "elastic", "total"});
  if (!(density > 0.0) || !std::isfinite(density))
    throw Error::input("invalid density", {"", "density", std::to_string(density), "> 0"});
  for (std::size_t d = 0; d < 2; ++d) {
    const std::string p = "disc[" + std::to_string(d) + "].";
    if (!(radius[d] > 0.0) || !std::isfinite(radius[d]))
      throw Error::input("invalid disc radius", {"", p + "radius", std::to_string(radius[d]), "> 0"});
    const DiscState& s = disc[d];
    require_finite(s.x, p + "x");
    require_finite(s.y, p + "y");
    require_finite(s.theta, p + "theta");
    require_finite(s.vx, p + "vx");
    require_finite(s.vy, p + "vy");
    require_finite(s.omega, p + "omega");
  }
  if (disc[0].x == disc[1].x && disc[0].y == disc[1].y)
    throw Error::input("the two disc centres coincide", {"", "disc[1].x", std::to_string(disc[1].x), "another centre than disc 0"});
}

const char* regime_name(Regime r) {
  switch (r) {
    case Regime::apart: return "apart";
    case Regime::stick: return "stick";
    case Regime::slip: return "slip";
    case Regime::clipped: return "clipped";
  }
  return "?";
}

TwoDiscModel::TwoDiscModel(const TwoDiscSetup& setup) : setup_(setup) {
  setup_.validate();
  // Its regime events (the cap, the slip's end, the rate s v_t - mu f_n' / k_t) are
  // written for a constant k_t.
  if (setup_.contact.tangential_law != 0)
    throw Error::input("the two-disc cross-check supports the constant tangential stiffness only",
                       {"", "contact.tangential_law",
                        std::string(dem::part_name(dem::TangentialLaws{}, setup_.contact.tangential_law)), "linear"});
  for (std::size_t d = 0; d < 2; ++d) {
    // The engine's formulas (dem/state.cpp), so both sides integrate the same masses.
    const double r = setup_.radius[d];
    mass_[d] = setup_.density * dem::pi * r * r;
    inertia_[d] = 0.5 * mass_[d] * r * r;
  }
  m_eff_ = dem::effective_mass(mass_[0], false, mass_[1], false);
  damping_ = dem::damping_coefficient(setup_.contact, m_eff_);
}

std::array<double, kStateSize> TwoDiscModel::initial_state() const {
  return state_vector(setup_.disc, 0.0);
}

std::array<double, kStateSize> TwoDiscModel::state_vector(const std::array<DiscState, 2>& discs,
                                                          double xi) const {
  std::array<double, kStateSize> y{};
  for (std::size_t d = 0; d < 2; ++d) {
    const DiscState &s = discs[d], &s0 = setup_.disc[d];
    const double v[6] = {s.x - s0.x, s.y - s0.y, s.theta - s0.theta, s.vx, s.vy, s.omega};
    for (std::size_t c = 0; c < 6; ++c) y[state_index(d, c)] = v[c];
  }
  y[kXi] = xi;
  return y;
}

DiscState TwoDiscModel::disc_state(const double* y, std::size_t d) const {
  const DiscState& s0 = setup_.disc[d];
  return {s0.x + y[state_index(d, 0)], s0.y + y[state_index(d, 1)],
          s0.theta + y[state_index(d, 2)], y[state_index(d, 3)], y[state_index(d, 4)],
          y[state_index(d, 5)]};
}

Mode TwoDiscModel::initial_mode(double* y) const {
  y[kXi] = 0.0;
  if (kinematics(y).delta < 0.0) return {Regime::apart, 0};
  return enter_contact(y);
}

PairKinematics TwoDiscModel::kinematics(const double* y) const {
  PairKinematics k;
  // Initial separation plus the relative displacement (the state holds displacements).
  const DiscState &p0 = setup_.disc[0], &p1 = setup_.disc[1];
  const double dx = (p1.x - p0.x) + (y[state_index(1, 0)] - y[state_index(0, 0)]);
  const double dy = (p1.y - p0.y) + (y[state_index(1, 1)] - y[state_index(0, 1)]);
  const double r0 = setup_.radius[0], r1 = setup_.radius[1];
  const dem::PairGeometry<double> g = dem::pair_geometry(dx, dy, r0, r1);
  k.distance = g.distance;
  if (!(k.distance > 0.0))
    throw Error::internal("two-disc model: non-finite or coincident centres",
                          {"", "distance", std::to_string(k.distance), "> 0"});
  k.nx = g.nx;
  k.ny = g.ny;
  k.delta = g.delta;
  const bool mid = setup_.contact.lever == dem::LeverArm::overlap_midpoint;
  k.arm0 = dem::lever_arm(mid, r0, k.delta);
  k.arm1 = dem::lever_arm(mid, r1, k.delta);
  const double tx = -k.ny, ty = k.nx;
  const double dvx = y[state_index(1, 3)] - y[state_index(0, 3)];
  const double dvy = y[state_index(1, 4)] - y[state_index(0, 4)];
  const double spin = k.arm0 * y[state_index(0, 5)] + k.arm1 * y[state_index(1, 5)];
  k.vn = dvx * k.nx + dvy * k.ny;  // the spin part is tangential
  k.vt_centres = dvx * tx + dvy * ty;
  k.vt = k.vt_centres - spin;
  k.damping = dem::normal_dashpot(setup_.contact, damping_, k.delta, r0, r1);
  k.fn_raw = dem::normal_force<false>(dem::elastic_normal_force(setup_.contact, k.delta, r0, r1), k.damping, k.vn);
  return k;
}

void TwoDiscModel::contact_force(Mode m, const double* y, double& f_n, double& f_t) const {
  f_n = f_t = 0.0;
  if (m.regime == Regime::apart || m.regime == Regime::clipped) return;
  f_n = kinematics(y).fn_raw;  // unclipped: the regime ends where it would be clipped
  f_t = m.regime == Regime::stick ? -setup_.contact.k_t * y[kXi]
                                  : -double(m.slip_sign) * setup_.contact.mu * f_n;
}

double TwoDiscModel::spring(Mode m, const double* y) const {
  if (m.regime == Regime::stick) return y[kXi];
  if (m.regime != Regime::slip || setup_.contact.k_t == 0.0) return 0.0;
  double f_n = 0.0, f_t = 0.0;
  contact_force(m, y, f_n, f_t);
  return -f_t / setup_.contact.k_t;
}

void TwoDiscModel::rhs(Mode m, const double* y, double* dydt) const {
  double f_n = 0.0, f_t = 0.0, arm0 = 0.0, arm1 = 0.0, nx = 1.0, ny = 0.0, vt = 0.0;
  if (m.regime == Regime::stick || m.regime == Regime::slip) {
    const PairKinematics k = kinematics(y);
    contact_force(m, y, f_n, f_t);
    arm0 = k.arm0;
    arm1 = k.arm1;
    nx = k.nx;
    ny = k.ny;
    vt = k.vt;
  }
  // Force on disc 1 (disc 0 gets the opposite), torques -a f_t on both.
  const dem::PairForce<double> pf = dem::contact_force(f_n, f_t, nx, ny, arm0, arm1);
  const double f[2][3] = {{-pf.fx, -pf.fy, pf.torque_i}, {pf.fx, pf.fy, pf.torque_j}};
  for (std::size_t d = 0; d < 2; ++d) {
    for (std::size_t c = 0; c < 3; ++c) dydt[state_index(d, c)] = y[state_index(d, c + 3)];
    dydt[state_index(d, 3)] = f[d][0] / mass_[d];
    dydt[state_index(d, 4)] = f[d][1] / mass_[d];
    dydt[state_index(d, 5)] = f[d][2] / inertia_[d];
  }
  dydt[kXi] = m.regime == Regime::stick ? vt : 0.0;
}

double TwoDiscModel::normal_force_rate(const PairKinematics& k) const {
  // f_n = f(delta) - c(delta) v_n with delta' = -v_n and v_n = dv . n, so, with k = df/d delta
  // the normal law's stiffness, c' its dashpot's slope and
  // v_n' = (a_1 - a_0) . n + dv . n' = f_n / m_eff + (dv . t)^2 / distance,
  // f_n' = -k v_n + c' v_n^2 - c v_n'.
  const dem::ContactCoefficients& p = setup_.contact;
  const double r0 = setup_.radius[0], r1 = setup_.radius[1];
  const double vn_rate = k.fn_raw / m_eff_ + k.vt_centres * k.vt_centres / k.distance;
  const double stiffness = dem::normal_stiffness(p, k.delta, r0, r1);
  const double c_slope = dem::normal_dashpot_slope(p, damping_, k.delta, r0, r1);
  return -stiffness * k.vn + c_slope * k.vn * k.vn - k.damping * vn_rate;
}

void TwoDiscModel::events(Mode m, const double* y, double* g) const {
  for (int e = 0; e < kEvents; ++e) g[e] = 1.0;
  const PairKinematics k = kinematics(y);
  g[0] = k.delta;
  if (m.regime == Regime::apart) return;
  g[1] = k.fn_raw;
  const dem::ContactCoefficients& p = setup_.contact;
  if (m.regime == Regime::stick) {
    const double cap = p.mu * (1.0 + kCapHysteresis) * k.fn_raw;
    g[2] = cap - p.k_t * y[kXi];
    g[3] = cap + p.k_t * y[kXi];
  } else if (m.regime == Regime::slip) {
    // (Sliding needs k_t > 0: with k_t = 0 the spring force is 0 and never reaches the cap.)
    g[2] = double(m.slip_sign) * k.vt - p.mu * normal_force_rate(k) / p.k_t;
  }
}

std::array<int, TwoDiscModel::kEvents> TwoDiscModel::event_directions(Mode m) const {
  switch (m.regime) {
    case Regime::apart: return {+1, 0, 0, 0};
    case Regime::stick: return {-1, -1, -1, -1};
    case Regime::slip: return {-1, -1, -1, 0};
    case Regime::clipped: return {-1, +1, 0, 0};
  }
  return {0, 0, 0, 0};
}

Mode TwoDiscModel::enter_contact(double* y) const {
  // An approaching pair whose force vanishes at the touch (no dashpot, or the Hertz law's,
  // zero at delta = 0) touches at f_n = 0 exactly; the force grows at once (every normal
  // law grows with delta), so it sticks rather than waits clipped for an event at its own
  // starting point.
  const PairKinematics k = kinematics(y);
  if (k.fn_raw > 0.0 || (k.fn_raw == 0.0 && k.vn < 0.0)) return enter_stick(0.0, y);
  y[kXi] = 0.0;
  return {Regime::clipped, 0};
}

Mode TwoDiscModel::enter_stick(double xi, double* y) const {
  y[kXi] = xi;
  const dem::ContactCoefficients& p = setup_.contact;
  const PairKinematics k = kinematics(y);
  const double cap = p.mu * k.fn_raw;
  for (int s : {+1, -1}) {
    const double margin = cap - double(s) * p.k_t * xi;
    if (margin > 1e-12 * (std::fabs(cap) + p.k_t * std::fabs(xi))) continue;
    // On the cap: stick only if the margin does not shrink.
    if (p.mu * normal_force_rate(k) - double(s) * p.k_t * k.vt < 0.0) return {Regime::slip, s};
  }
  return {Regime::stick, 0};
}

Mode TwoDiscModel::transition(Mode m, const int* fired, double* y) const {
  const dem::ContactCoefficients& p = setup_.contact;
  // Contact opening or closing first: it decides whether the other events mean anything.
  if (fired[0]) {
    if (m.regime == Regime::apart) return enter_contact(y);
    y[kXi] = 0.0;
    return {Regime::apart, 0};
  }
  if (fired[1]) {
    if (m.regime == Regime::clipped) return enter_stick(0.0, y);
    y[kXi] = 0.0;
    return {Regime::clipped, 0};
  }
  if (m.regime == Regime::stick && (fired[2] || fired[3]))
    return {Regime::slip, fired[2] ? +1 : -1};
  if (m.regime == Regime::slip && fired[2])
    return enter_stick(double(m.slip_sign) * p.mu * kinematics(y).fn_raw / p.k_t, y);
  throw Error::internal("two-disc model: an event without a regime change",
                        {"", "regime", regime_name(m.regime), "an event of this regime"});
}

}  // namespace gsr::crosscheck
