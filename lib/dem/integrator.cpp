// Time integrators, applied coordinate by coordinate to q in {x, y, theta} with the scaled
// derivatives q0 = q, q1 = h q', q2 = h^2 q''/2, q3 = h^3 q'''/6 (h = time step).
//
// Gear 4-value predictor-corrector (Allen & Tildesley, "Computer simulation of liquids",
// sec. 3.2), for q'' = a(q, q'):
//   predict (Taylor, Pascal's triangle):
//     q0p = q0 + q1 + q2 + q3,  q1p = q1 + 2 q2 + 3 q3,  q2p = q2 + 3 q3,  q3p = q3
//   evaluate the force at the predicted position q0p AND predicted velocity q1p / h
//   (the normal dashpot depends on the velocity), and the misfit
//     D = h^2 a(q0p, q1p/h) / 2 - q2p
//   correct: q_k = q_kp + c_k D with c = (1/6, 5/6, 1, 1/3).
//   Start-up: q2 from the force at t0. q3 must be consistent too: q3 = 0 on a trajectory
//   with a nonzero third derivative leaves a lasting O(h^2) error. We take
//   b = (a(t0+h) - a(t0))/h, a forward difference along the Taylor expansion
//   (x0 + h v0 + h^2 a0/2, v0 + h a0), i.e. q3 = (D_probe)/3 where D_probe = h^2 a_probe/2 - q2;
//   its O(h) error in b is O(h^4) in q3, below the scheme's own local error. A forward
//   (not central) difference stays valid when a contact opens exactly at t0.
//   A contact that opens or closes during a step makes a jump (or, with clipping, a kink)
//   in a: the corrector spreads the jump over the next steps through q3 (local O(h)
//   velocity error proportional to the jump), as in any fixed-step scheme.
//
// Velocity Verlet in the same variables (q1 = h v, q2 = h^2 a / 2):
//   q0 <- q0 + q1 + q2                      (x(t+h) = x + h v + h^2 a/2)
//   force at q0 and at a velocity estimate v* of v(t+h):
//     extrapolated: v* = v + h a        (q1 + 2 q2)/h, error O(h^2): scheme second order
//     half_step:    v* = v + h a / 2    (q1 + q2)/h, as LAMMPS: error O(h): first order
//   q1 <- q1 + q2 + q2_new,  q2 <- q2_new   (v(t+h) = v + h (a + a_new)/2)
#include "dem/integrator.hpp"

#include <string>

#include "core/error.hpp"
#include "dem/vector_width.hpp"

namespace gsr::dem {

// The loops themselves are in integrator_loops.inc, compiled once per vector width; the
// integrator calls those of the width vector_width.hpp chooses (every width: same bits).
namespace {

// Gear corrector coefficients, as in Integrator (the loops cannot see its members).
constexpr double kC0 = Integrator::c0, kC1 = Integrator::c1, kC3 = Integrator::c3;

namespace baseline {
#include "dem/integrator_loops.inc"
}  // namespace baseline

// The wider loops exist on x86-64 only (vector_width.cpp offers them there); GCC takes the
// target from a pragma, Clang (which ignores that pragma) from an attribute on every function.
#if defined(__x86_64__)
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2")
#endif
namespace avx2 {
#include "dem/integrator_loops.inc"
}  // namespace avx2
#if defined(__clang__)
#pragma clang attribute pop
#pragma clang attribute push(__attribute__((target("avx512f"))), apply_to = function)
#else
#pragma GCC pop_options
#pragma GCC push_options
#pragma GCC target("avx512f")
#endif
namespace avx512 {
#include "dem/integrator_loops.inc"
}  // namespace avx512
#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif
#else
namespace avx2 = baseline;
namespace avx512 = baseline;
#endif

}  // namespace

// One width's loops.
struct IntegratorLoops {
  decltype(&baseline::predict_gear) predict_gear;
  decltype(&baseline::predict_verlet) predict_verlet;
  decltype(&baseline::correct_gear) correct_gear;
  decltype(&baseline::correct_verlet) correct_verlet;
  decltype(&baseline::correct_predict_gear) correct_predict_gear;
  decltype(&baseline::correct_predict_verlet) correct_predict_verlet;
};

namespace {

#define GSR_LOOP_TABLE(ns)                                                                            \
  IntegratorLoops{ns::predict_gear, ns::predict_verlet, ns::correct_gear, ns::correct_verlet,        \
                  ns::correct_predict_gear, ns::correct_predict_verlet}
const IntegratorLoops kBaseline = GSR_LOOP_TABLE(baseline);
const IntegratorLoops kAvx2 = GSR_LOOP_TABLE(avx2);
const IntegratorLoops kAvx512 = GSR_LOOP_TABLE(avx512);
#undef GSR_LOOP_TABLE

const IntegratorLoops& loops_of(VectorWidth w) {
  switch (w) {
    case VectorWidth::avx2: return kAvx2;
    case VectorWidth::avx512: return kAvx512;
    case VectorWidth::baseline: break;
  }
  return kBaseline;
}

}  // namespace

Integrator::Integrator(Scheme scheme, VerletVelocity vv, double h)
    : scheme_(scheme), vv_(vv), h_(h), inv_h_(1.0 / h), half_h2_(0.5 * h * h),
      loops_(&loops_of(chosen_vector_width())) {
  if (!(h > 0.0))
    throw Error::input("time step must be positive", {"", "dt", std::to_string(h), "> 0"});
}

double Integrator::verlet_k() const { return vv_ == VerletVelocity::extrapolated ? 2.0 : 1.0; }

void Integrator::predict(Coordinate c, double* v, const std::uint8_t* fixed,
                         std::size_t n) const {
  (void)fixed;  // fixed discs have q1 = q2 = q3 = 0: they stay, with v = 0
  if (scheme_ == Scheme::gear4)
    loops_->predict_gear(c.q0, c.q1, c.q2, c.q3, v, inv_h_, n);
  else
    loops_->predict_verlet(c.q0, c.q1, c.q2, v, verlet_k(), inv_h_, n);
}

void Integrator::correct_predict(Coordinate c, double* v, const double* force,
                                 const double* inv_m, double a_const, const double* mobile,
                                 std::size_t n) const {
  if (scheme_ == Scheme::gear4) {
    loops_->correct_predict_gear(c.q0, c.q1, c.q2, c.q3, v, force, inv_m, mobile, half_h2_, a_const,
                                 inv_h_, n);
    return;
  }
  loops_->correct_predict_verlet(c.q0, c.q1, c.q2, v, force, inv_m, mobile, half_h2_, a_const,
                                 verlet_k(), inv_h_, n);
}

void Integrator::correct(Coordinate c, const double* force, const double* inv_m,
                         double a_const, const double* mobile, std::size_t n) const {
  if (scheme_ == Scheme::gear4)
    loops_->correct_gear(c.q0, c.q1, c.q2, c.q3, force, inv_m, mobile, half_h2_, a_const, n);
  else
    loops_->correct_verlet(c.q1, c.q2, force, inv_m, mobile, half_h2_, a_const, n);
}

void Integrator::start_second(Coordinate c, const double* force, const double* inv_m,
                              double a_const, const std::uint8_t* fixed,
                              std::size_t n) const {
  for (std::size_t i = 0; i < n; ++i) {
    c.q3[i] = 0.0;
    if (fixed[i]) {
      c.q1[i] = c.q2[i] = 0.0;
      continue;
    }
    c.q2[i] = half_h2_ * (force[i] * inv_m[i] + a_const);
  }
}

void Integrator::probe_state(Coordinate c, double* x, double* v, const std::uint8_t* fixed,
                             std::size_t n) const {
  for (std::size_t i = 0; i < n; ++i) {
    if (fixed[i]) {
      x[i] = c.q0[i];
      v[i] = 0.0;
      continue;
    }
    x[i] = c.q0[i] + c.q1[i] + c.q2[i];
    v[i] = (c.q1[i] + 2.0 * c.q2[i]) * inv_h_;
  }
}

void Integrator::start_third(Coordinate c, const double* force_probe, const double* inv_m,
                             double a_const, const std::uint8_t* fixed,
                             std::size_t n) const {
  if (scheme_ != Scheme::gear4) return;
  for (std::size_t i = 0; i < n; ++i) {
    if (fixed[i]) continue;
    const double q2_probe = half_h2_ * (force_probe[i] * inv_m[i] + a_const);
    c.q3[i] = (q2_probe - c.q2[i]) / 3.0;
  }
}

}  // namespace gsr::dem
