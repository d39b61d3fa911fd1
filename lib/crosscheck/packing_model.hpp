// An overload of a settled packing as a first-order ODE y' = f(t, y) for a reference
// integrator: N discs (mobile ones and fixed bottom grains), periodic in x, gravity on the
// mobile discs, the engine's contact law (dem/contact_law.cpp) on a FIXED contact list --
// the touching pairs of an engine snapshot, with their image shift, damping coefficient
// and tangential spring -- and an extra force on one grain, ramped continuously:
//   F(t) = F0 min(t / T_ramp, 1).
//
// Within one regime of every contact the law is smooth; the model holds while, for every
// network contact, the overlap stays > 0, the total normal force k_n delta - c v_n stays
// > 0 (no clipping) and the spring stays inside the Coulomb cap (sticking: dxi/dt = v_t),
// and while no other candidate pair of the snapshot closes. Those are the event functions
// (events()); the CVODE driver (packing_cvode.hpp) stops at the first one that reaches 0.
// Supported law switches: clipped normal force, Coulomb cap on the total normal force (the
// project's model), either lever arm, any damping model (the coefficient is per pair).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/engine.hpp"

namespace gsr::crosscheck {

// The extra force: F0 = (fx, fy) on disc `disc`, reached at t = ramp_time, then constant.
struct PackingLoad {
  std::uint32_t disc = 0;
  double fx = 0.0, fy = 0.0;
  double ramp_time = 0.0;  // > 0
  // The factor min(t / ramp_time, 1) of F0 at time t.
  double factor(double t) const { return t >= ramp_time ? 1.0 : t / ramp_time; }
};

// A network contact (touching in the snapshot) and a candidate pair that is not.
struct NetworkContact {
  std::uint32_t i = 0, j = 0;  // separation x_j - x_i + shift, i < j
  double shift = 0.0;
  double damping = 0.0;  // c of the pair (ContactRecord::damping)
  double xi0 = 0.0;      // tangential spring at t = 0
};
struct CandidatePair {
  std::uint32_t i = 0, j = 0;
  double shift = 0.0;
};

enum class EventKind { opening, clipping, slip, closing };
const char* event_kind_name(EventKind k);

// What an event function describes: its kind and the pair.
struct EventSite {
  EventKind kind = EventKind::opening;
  std::uint32_t i = 0, j = 0;
};

// One output time of a run, in the same form for every integrator: displacements from
// t = 0 and velocities of the mobile discs (PackingModel::mobile() order), the contact
// forces on each fixed disc (PackingModel::bottom() order), the spring xi of each network
// contact and, from the reference only, its rate v_t; and the rate of change of the
// total momentum, sum m a over the mobile discs (at rest it is 0 and the bottom carries
// weight + load exactly: sum F_bottom = F_ext - W - sum m a).
struct PackingSample {
  double t = 0.0;
  std::vector<double> ux, uy, utheta, vx, vy, omega;
  std::vector<double> bottom_fx, bottom_fy;
  std::vector<double> xi, xi_rate;  // per network contact (xi_rate: PackingModel only)
  double momentum_rate_x = 0.0, momentum_rate_y = 0.0;
};

class PackingModel {
 public:
  // Contacts: the touching pairs of the snapshot (fixed-fixed pairs never interact);
  // candidates: its other pairs. Throws gsr::Error::input for unsupported law switches, a
  // load on a fixed or missing disc, a network contact already at the Coulomb cap or with
  // no positive total normal force (it would be an event at t = 0), a bad ramp time.
  PackingModel(const dem::EngineSnapshot& snapshot, const dem::EngineParams& params, const PackingLoad& load);

  // The engine's spring leads the exact one by (h/2) v_t (rectangle rule, spring_bias.hpp).
  // With lead = h/2 the model's forces use the spring xi + lead v_t, i.e. the engine's
  // leading error term put into the exact equations; 0 (default) is the exact law.
  void set_spring_lead(double lead) { spring_lead_ = lead; }

  const dem::EngineParams& params() const { return params_; }
  const PackingLoad& load() const { return load_; }
  const std::vector<std::uint32_t>& mobile() const { return mobile_; }  // disc indices, ascending
  const std::vector<std::uint32_t>& bottom() const { return bottom_; }  // fixed discs, ascending
  const std::vector<NetworkContact>& contacts() const { return contacts_; }
  const std::vector<CandidatePair>& candidates() const { return candidates_; }
  double mass(std::uint32_t disc) const { return mass_[disc]; }

  // State: per mobile disc k, at 6k .. 6k+5: ux, uy, utheta (displacements from t = 0),
  // vx, vy, omega; then the spring xi of contact c at 6 M + c. Displacements keep the
  // integrator's relative accuracy on the motion, not on where the disc sits in the box.
  std::size_t state_size() const { return 6 * mobile_.size() + contacts_.size(); }
  std::size_t xi_index(std::size_t contact) const { return 6 * mobile_.size() + contact; }
  std::vector<double> initial_state() const;
  // Natural size of each component (overlap under one mean grain weight, that over t_c,
  // over R_min for angles): tolerances and difference quotients are scaled by it.
  std::vector<double> component_scales() const;

  void rhs(double t, const double* y, double* dydt) const;

  // Contact forces at state y: per disc, the sum over its network contacts (external force
  // and gravity excluded), and per contact f_n (total, unclipped: > 0 in the model's
  // regime) and f_t along t = (-n_y, n_x), and the spring the force sees (xi + lead v_t).
  struct Forces {
    std::vector<double> fx, fy, torque;
    std::vector<double> f_n, f_t, spring;
  };
  Forces contact_forces(const double* y) const;
  PackingSample sample(double t, const double* y) const;

  // Event functions, all > 0 inside the model's regime; their zeros end it. Per contact c:
  // 3c = overlap, 3c+1 = k_n delta - c v_n, 3c+2 = mu f_n - k_t |xi|; then per candidate
  // pair k: 3 C + k = centre distance - R_i - R_j (the gap).
  std::size_t event_count() const { return 3 * contacts_.size() + candidates_.size(); }
  void events(const double* y, double* g) const;
  EventSite event_site(std::size_t k) const;

  // Which state components each RHS row depends on, for a sparse Jacobian: disc k's rows
  // depend on the discs it touches (discs_touching) and the springs of its contacts.
  const std::vector<std::vector<std::uint32_t>>& mobile_neighbours() const { return neighbours_; }
  const std::vector<std::vector<std::uint32_t>>& mobile_contacts() const { return disc_contacts_; }
  std::int64_t mobile_slot(std::uint32_t disc) const { return slot_[disc]; }  // -1 for fixed

 private:
  struct Geometry;
  Geometry geometry(const NetworkContact& c, const double* y) const;
  double position_x(std::uint32_t disc, const double* y) const;
  double position_y(std::uint32_t disc, const double* y) const;

  dem::EngineParams params_;
  PackingLoad load_;
  std::vector<double> x0_, y0_, radius_, mass_, inertia_;
  std::vector<double> ext_fx_, ext_fy_;  // constant external forces of the snapshot
  std::vector<double> v0x_, v0y_, w0_;   // initial velocities
  std::vector<std::int64_t> slot_;
  std::vector<std::uint32_t> mobile_, bottom_;
  std::vector<NetworkContact> contacts_;
  std::vector<CandidatePair> candidates_;
  std::vector<std::vector<std::uint32_t>> neighbours_, disc_contacts_;  // per mobile slot
  double length_scale_ = 0.0, time_scale_ = 0.0, r_min_ = 0.0;
  double spring_lead_ = 0.0;
};

}  // namespace gsr::crosscheck
