// The DEM engine: owns the discs' state, the neighbour list with the contact history, the
// contact law and the integrator, and advances them by fixed time steps.
//
//   Engine e(packing, params);   // checks params and dt, initialises the Gear derivatives
//   e.run(1000);                 // or e.step()
//   EngineSnapshot s = e.snapshot();  Engine f(s, params);  // continues bit for bit
//
// Each step: predict (integrator) -> rebuild the neighbour list if a disc moved more than
// skin/2 -> contact forces at the predicted positions and velocities (ascending (i, j)) ->
// correct (integrator). Gravity acts on mobile discs only; fixed discs never move and the
// force on them is recorded.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/integrator.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/state.hpp"

namespace gsr::dem {

struct EngineParams {
  ContactCoefficients contact;
  double density = 1.0;  // 2D density: m = density * pi * R^2
  double gravity = 1.0;  // g along -y, on mobile discs only
  double dt = 0.0;       // time step (see timestep.hpp: dt = t_c / n)
  Scheme scheme = Scheme::gear4;
  VerletVelocity verlet_velocity = VerletVelocity::extrapolated;
  double skin = 0.2;  // Verlet skin (absolute length)
  // Blow-up: kinetic energy above blowup_factor * energy reference (see Engine), checked
  // with the finiteness of the state every energy_check_interval steps.
  double blowup_factor = 100.0;
  std::size_t energy_check_interval = 100;

  // Throws gsr::Error::input naming the key.
  void validate() const;

  // The model's parameters by name (ContactCoefficients::visit has the protocol); the blow-up
  // guard is not part of the model.
  template <class V>
  void visit(V& v) {
    contact.visit(v);
    v.value("density", density, "mass/length^2", "2D density: m = density pi R^2");
    v.value("gravity", gravity, "length/time^2", "gravitational acceleration along -y");
    v.value("dt", dt, "time", "time step");
    v.value("skin", skin, "length", "Verlet skin of the neighbour list");
    v.option("scheme", scheme, 2, "scheme (0 Gear, 1 velocity Verlet)");
    v.option("verlet_velocity", verlet_velocity, 2, "verlet_velocity");
  }
};

// The complete dynamical state: restoring it into a fresh Engine with the same params
// continues bit for bit. Plain vectors, to be written out by the artifact layer.
struct EngineSnapshot {
  std::uint64_t step = 0;
  double dt = 0.0;
  double width = 0.0;
  Scheme scheme = Scheme::gear4;
  std::vector<double> radius;
  std::vector<std::uint8_t> fixed;
  Derivatives x, y, theta;  // scaled derivatives (state.hpp)
  std::vector<double> fx, fy, torque;  // forces of the last evaluation
  std::vector<double> external_fx, external_fy;
  std::vector<ContactRecord> pairs;  // candidate pairs with contact history, (i, j) order
  std::vector<double> x_ref, y_ref;  // positions at the last neighbour-list build
  std::uint64_t rebuilds = 0;
  double energy_reference = 0.0;
  std::uint64_t contacts_made = 0, contacts_broken = 0;  // not yet taken
  std::uint64_t touching = 0, sliding = 0;
};

struct Vec2 {
  double x = 0.0, y = 0.0;
};

struct ContactChanges {
  std::uint64_t made = 0, broken = 0;
};

class Engine {
 public:
  // From an initial condition: validates, refuses a dt above the stability limit,
  // builds the neighbour list and initialises q2 (force at t0) and q3 (integrator.cpp).
  // Contacts present at t0 are not counted as "made".
  Engine(const Packing& packing, const EngineParams& params);
  // From a snapshot (same dt and scheme as when it was taken). The time step is checked
  // against the stability limit of params (which may differ from the snapshot's model);
  // TimeStepCheck::bypass skips that, for studies and tests that push a run past the
  // limit on purpose (bench/stability_map.cpp, tests/dem/test_engine.cpp).
  enum class TimeStepCheck { enforce, bypass };
  Engine(const EngineSnapshot& snapshot, const EngineParams& params,
         TimeStepCheck check = TimeStepCheck::enforce);

  void step();
  void run(std::size_t steps);
  EngineSnapshot snapshot() const;

  // Discs and their physical state.
  std::size_t size() const { return state_.size(); }
  const ParticleState& state() const { return state_; }
  double width() const { return box_.width; }
  // Sum of the external forces applied with set_external_force.
  Vec2 total_external_force() const;
  const EngineParams& params() const { return params_; }
  const Box& box() const { return box_; }
  std::uint64_t step_count() const { return step_; }
  double time() const { return double(step_) * params_.dt; }
  double x(std::size_t i) const { return state_.x[0][i]; }  // not wrapped between builds
  double y(std::size_t i) const { return state_.y[0][i]; }
  double theta(std::size_t i) const { return state_.theta[0][i]; }
  double vx(std::size_t i) const { return state_.x[1][i] * inv_h_; }
  double vy(std::size_t i) const { return state_.y[1][i] * inv_h_; }
  double omega(std::size_t i) const { return state_.theta[1][i] * inv_h_; }

  // Forces and torques of the last evaluation (contacts + external; gravity excluded),
  // at the predicted state of the last step.
  const std::vector<double>& force_x() const { return fx_; }
  const std::vector<double>& force_y() const { return fy_; }
  const std::vector<double>& torque() const { return tq_; }
  Vec2 total_force_on_fixed() const;
  double total_weight() const;  // sum of m g over mobile discs

  double translational_kinetic_energy() const;
  double rotational_kinetic_energy() const;
  double kinetic_energy() const {
    return translational_kinetic_energy() + rotational_kinetic_energy();
  }

  // Contacts.
  const std::vector<ContactRecord>& pairs() const { return nlist_.pairs(); }
  std::size_t touching_contacts() const { return touching_; }
  std::size_t sliding_contacts() const { return sliding_; }
  ContactChanges take_contact_changes();  // made/broken since the last call
  std::vector<std::uint32_t> contacts_per_disc() const;
  // The force of every touching contact at the current (corrected) state, without
  // advancing the springs: (i, j, periodic shift, f_n, f_t) in pair order. Read-only.
  struct ContactForceEntry {
    std::uint32_t i, j;
    double shift, f_n, f_t;
  };
  std::vector<ContactForceEntry> contact_forces() const;
  std::size_t neighbor_rebuilds() const { return nlist_.rebuild_count(); }

  // External force on disc i (e.g. the overload), constant until changed. Raises the
  // energy reference by the growth of |F| on that disc times the height of the packing,
  // the most extra work it can do (a ramp of many calls raises it by |F_final| x height).
  void set_external_force(std::size_t i, double fx, double fy);
  // Blow-up threshold: kinetic energy > blowup_factor * reference, the reference being the
  // initial kinetic + gravitational (above the lowest disc) + elastic energy, raised by
  // set_external_force.
  double energy_reference() const { return energy_reference_; }

 private:
  void evaluate_forces(const double* x, const double* y, double dt_inc);
  // The stages of a step (run()), over the three coordinates x, y, theta, each with its
  // velocity, force, inverse mass or inertia and constant acceleration (gravity on y).
  struct Axis {
    Coordinate q;
    double* v;
    const double* f;
    const double* inv_m;
    double a_const;
  };
  std::array<Axis, 3> axes();
  void predict_all();
  void forces_at_prediction();
  void correct_all();
  void correct_predict_all();
  void check_health() const;
  Coordinate coordinate(Derivatives& d) { return {d[0].data(), d[1].data(), d[2].data(), d[3].data()}; }
  void allocate_work();

  EngineParams params_;
  Box box_;
  ParticleState state_;
  NeighborList nlist_;
  Integrator integ_;
  double inv_h_;
  std::uint64_t step_ = 0;
  std::vector<double> vx_, vy_, w_;      // velocities at which forces are evaluated
  std::vector<double> fx_, fy_, tq_;     // forces of the last evaluation
  std::vector<double> ext_fx_, ext_fy_;  // external forces
  ContactEvents events_;
  std::size_t touching_ = 0, sliding_ = 0;
  double energy_reference_ = 0.0;
};

}  // namespace gsr::dem
