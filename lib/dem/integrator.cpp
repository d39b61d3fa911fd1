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

namespace gsr::dem {

Integrator::Integrator(Scheme scheme, VerletVelocity vv, double h)
    : scheme_(scheme), vv_(vv), h_(h), inv_h_(1.0 / h), half_h2_(0.5 * h * h) {
  if (!(h > 0.0))
    throw Error::input("time step must be positive", {"", "dt", std::to_string(h), "> 0"});
}

// The loops below have no branch on the fixed flag, so that the compiler can vectorise
// them (element-wise IEEE operations: same bits). Fixed discs stay put because their
// q1 = q2 = q3 = 0 (the predictor adds exact zeros) and their correction is multiplied by
// mobile[i] = 0. The loops are free functions of plain restrict pointers: GCC vectorises
// them; as member code it did not.
namespace {

// The schemes on one element, shared by the separate loops and the joined ones (so that
// correct_predict does exactly what correct followed by predict does).
inline double gear_misfit(double f, double im, double mobile, double q2, double half_h2,
                          double a_const) {
  return mobile * (half_h2 * (f * im + a_const) - q2);
}
inline void gear_correct(double& q0, double& q1, double& q2, double& q3, double d) {
  q0 += Integrator::c0 * d;
  q1 += Integrator::c1 * d;
  q2 += d;  // c2 = 1
  q3 += Integrator::c3 * d;
}
inline void gear_predict(double& q0, double& q1, double& q2, double q3) {
  const double a = q1, b = q2;
  q0 += a + b + q3;
  q1 = a + 2.0 * b + 3.0 * q3;
  q2 = b + 3.0 * q3;
}
inline double verlet_q2(double f, double im, double mobile, double half_h2, double a_const) {
  return mobile * (half_h2 * (f * im + a_const));
}

void predict_gear(double* __restrict q0, double* __restrict q1, double* __restrict q2,
                  const double* __restrict q3, double* __restrict v, double inv_h,
                  std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    double x = q0[i], a = q1[i], b = q2[i];
    gear_predict(x, a, b, q3[i]);
    q0[i] = x;
    q1[i] = a;
    q2[i] = b;
    v[i] = a * inv_h;
  }
}

void predict_verlet(double* __restrict q0, const double* __restrict q1,
                    const double* __restrict q2, double* __restrict v, double k, double inv_h,
                    std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    q0[i] += q1[i] + q2[i];
    v[i] = (q1[i] + k * q2[i]) * inv_h;
  }
}

void correct_gear(double* __restrict q0, double* __restrict q1, double* __restrict q2,
                  double* __restrict q3, const double* __restrict f, const double* __restrict im,
                  const double* __restrict mobile, double half_h2, double a_const, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const double d = gear_misfit(f[i], im[i], mobile[i], q2[i], half_h2, a_const);
    double x = q0[i], a = q1[i], b = q2[i], e = q3[i];
    gear_correct(x, a, b, e, d);
    q0[i] = x;
    q1[i] = a;
    q2[i] = b;
    q3[i] = e;
  }
}

void correct_verlet(double* __restrict q1, double* __restrict q2, const double* __restrict f,
                    const double* __restrict im, const double* __restrict mobile, double half_h2,
                    double a_const, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const double q2_new = verlet_q2(f[i], im[i], mobile[i], half_h2, a_const);
    q1[i] += q2[i] + q2_new;
    q2[i] = q2_new;
  }
}

// Gear joined in two passes: the misfits, then corrector and predictor per element (one
// loop for both was slower: one long chain of dependent operations per element).
void misfit_gear(double* __restrict d, const double* __restrict q2, const double* __restrict f,
                 const double* __restrict im, const double* __restrict mobile, double half_h2,
                 double a_const, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) d[i] = gear_misfit(f[i], im[i], mobile[i], q2[i], half_h2, a_const);
}

void correct_predict_gear(double* __restrict q0, double* __restrict q1, double* __restrict q2,
                          double* __restrict q3, double* __restrict v, const double* __restrict d,
                          double inv_h, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    double x = q0[i], a = q1[i], b = q2[i], e = q3[i];
    gear_correct(x, a, b, e, d[i]);
    gear_predict(x, a, b, e);
    q0[i] = x;
    q1[i] = a;
    q2[i] = b;
    q3[i] = e;
    v[i] = a * inv_h;
  }
}

void correct_predict_verlet(double* __restrict q0, double* __restrict q1, double* __restrict q2,
                            double* __restrict v, const double* __restrict f,
                            const double* __restrict im, const double* __restrict mobile,
                            double half_h2, double a_const, double k, double inv_h,
                            std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const double q2_new = verlet_q2(f[i], im[i], mobile[i], half_h2, a_const);
    const double q1_new = q1[i] + (q2[i] + q2_new);
    q0[i] += q1_new + q2_new;
    q1[i] = q1_new;
    q2[i] = q2_new;
    v[i] = (q1_new + k * q2_new) * inv_h;
  }
}

}  // namespace

double Integrator::verlet_k() const { return vv_ == VerletVelocity::extrapolated ? 2.0 : 1.0; }

void Integrator::predict(Coordinate c, double* v, const std::uint8_t* fixed,
                         std::size_t n) const {
  (void)fixed;  // fixed discs have q1 = q2 = q3 = 0: they stay, with v = 0
  if (scheme_ == Scheme::gear4)
    predict_gear(c.q0, c.q1, c.q2, c.q3, v, inv_h_, n);
  else
    predict_verlet(c.q0, c.q1, c.q2, v, verlet_k(), inv_h_, n);
}

void Integrator::correct_predict(Coordinate c, double* v, const double* force,
                                 const double* inv_m, double a_const, const double* mobile,
                                 std::size_t n) {
  if (scheme_ == Scheme::gear4) {
    misfit_.resize(n);
    misfit_gear(misfit_.data(), c.q2, force, inv_m, mobile, half_h2_, a_const, n);
    correct_predict_gear(c.q0, c.q1, c.q2, c.q3, v, misfit_.data(), inv_h_, n);
    return;
  }
  correct_predict_verlet(c.q0, c.q1, c.q2, v, force, inv_m, mobile, half_h2_, a_const,
                         verlet_k(), inv_h_, n);
}

void Integrator::correct(Coordinate c, const double* force, const double* inv_m,
                         double a_const, const double* mobile, std::size_t n) const {
  if (scheme_ == Scheme::gear4)
    correct_gear(c.q0, c.q1, c.q2, c.q3, force, inv_m, mobile, half_h2_, a_const, n);
  else
    correct_verlet(c.q1, c.q2, force, inv_m, mobile, half_h2_, a_const, n);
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
