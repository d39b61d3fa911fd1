// Time integration of the discs' translations and rotations: the 4-value Gear
// predictor-corrector (the paper's scheme) and, selectable, velocity Verlet. Both work on
// the scaled derivatives of state.hpp, one coordinate array at a time, and are split in a
// predict stage (move to t+h, give the velocity at which forces are evaluated) and a
// correct stage (finish the step from the force at that predicted state).
#pragma once

#include <cstddef>
#include <cstdint>

namespace gsr::dem {

enum class Scheme { gear4, velocity_verlet };

struct IntegratorLoops;  // the loops of one vector width (integrator.cpp)

// Velocity fed to the (velocity-dependent) forces by velocity Verlet.
enum class VerletVelocity {
  extrapolated,  // v(t) + h a(t): second order with a dashpot (default)
  half_step,     // v(t) + h a(t)/2, as LAMMPS fix nve: first order with a dashpot
};

// One coordinate of n discs: pointers to its four scaled-derivative arrays.
struct Coordinate {
  double* q0;
  double* q1;
  double* q2;
  double* q3;
};

class Integrator {
 public:
  Integrator(Scheme scheme, VerletVelocity vv, double h);

  Scheme scheme() const { return scheme_; }
  VerletVelocity verlet_velocity() const { return vv_; }
  double h() const { return h_; }

  // Stage 1: advance q to t+h (predictor) and write the velocity at which the forces are
  // to be evaluated into v (unscaled). Fixed discs (fixed[i] != 0) stay, with v = 0.
  void predict(Coordinate c, double* v, const std::uint8_t* fixed, std::size_t n) const;

  // Stage 2: finish the step from the acceleration force*inv_m + a_const evaluated at the
  // predicted state (a_const: gravity). mobile[i] = 0 (fixed disc) makes the correction
  // an exact zero.
  void correct(Coordinate c, const double* force, const double* inv_m, double a_const,
               const double* mobile, std::size_t n) const;

  // correct() of this step and predict() of the next in one call: the same operations on
  // every element, hence the same bits, in one pass over memory: each q_k is loaded and
  // stored once instead of twice.
  void correct_predict(Coordinate c, double* v, const double* force, const double* inv_m,
                       double a_const, const double* mobile, std::size_t n) const;

  // Start-up, from q0 and q1 (= h v) set by the caller:
  // (a) q2 = h^2 a(t0) / 2 from the force at t0;
  void start_second(Coordinate c, const double* force, const double* inv_m, double a_const,
                    const std::uint8_t* fixed, std::size_t n) const;
  // (b) the probe state one step ahead along the Taylor expansion, q0 + q1 + q2 and its
  //     velocity (q1 + 2 q2)/h, at which the caller evaluates the force again;
  void probe_state(Coordinate c, double* x, double* v, const std::uint8_t* fixed,
                   std::size_t n) const;
  // (c) q3 = h^3 b / 6 with b = (a(t0+h) - a(t0))/h (forward difference; Gear only).
  void start_third(Coordinate c, const double* force_probe, const double* inv_m,
                   double a_const, const std::uint8_t* fixed, std::size_t n) const;

  // Gear corrector coefficients (Allen & Tildesley, 4 values, second-order ODE).
  static constexpr double c0 = 1.0 / 6.0, c1 = 5.0 / 6.0, c2 = 1.0, c3 = 1.0 / 3.0;

 private:
  Scheme scheme_;
  VerletVelocity vv_;
  double h_, inv_h_, half_h2_;
  const IntegratorLoops* loops_;  // of the vector width chosen at construction
  double verlet_k() const;      // velocity estimate (q1 + k q2) / h of velocity Verlet
};

}  // namespace gsr::dem
