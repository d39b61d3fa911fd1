// Time-step choice and stability limits.
//
// Binary contact time of a pair of reduced mass m_eff: the half period of the undamped
// linear spring, t_c = pi sqrt(m_eff / k_n) (used to set dt = t_c / n). The damped one is
// t_c,damped = pi / (w sqrt(1 - zeta^2)), w = sqrt(k_n / m_eff), for zeta < 1.
//
// Stability: one step of a scheme applied to the damped oscillator
//   x'' = -w^2 x - 2 zeta w x'
// is a linear map of its (scaled) variables, the amplification matrix A(w h, zeta). The
// scheme is stable when the spectral radius rho(A) <= 1. A is built by running the very
// Integrator of integrator.cpp on the unit vectors, so the analysis cannot drift from the
// code. The limit (w h)_max(zeta) is found by a scan and a bisection.
#pragma once

#include <Eigen/Core>

#include "dem/contact_law.hpp"
#include "dem/integrator.hpp"
#include "dem/state.hpp"

namespace gsr::dem {

double undamped_contact_time(double k_n, double m_eff);
// Infinity for zeta >= 1 (no oscillation).
double damped_contact_time(double k_n, double m_eff, double zeta);

// Smallest reduced mass among the pairs that can touch (two lightest mobile discs, or the
// lightest mobile disc against a fixed one).
double smallest_pair_mass(const ParticleState& s);
double largest_pair_mass(const ParticleState& s);

// Amplification matrix of one step (4x4; for velocity Verlet the q3 row and column are 0).
Eigen::Matrix4d amplification_matrix(Scheme scheme, VerletVelocity vv, double omega_h,
                                     double zeta);
double spectral_radius(const Eigen::Matrix4d& a);
// Largest w h with rho <= 1 + 1e-12 on the whole interval (0, w h].
double stability_limit(Scheme scheme, VerletVelocity vv, double zeta);

// The binding mode of a set of discs at time step dt: the normal mode of every pair mass in
// [m_min, m_max] (normal stiffness k_n, damping ratio from the damping model) and the
// undamped tangential-rotational mode (stiffness k_t, inverse mass 3/m_eff for discs).
//
// The engine enforces kPackingStabilityFactor times that single-contact limit: in a packing
// a light disc with several contacts has modes faster than any single contact's (and the
// tangential modes mix with the normal dashpots), and the measured ci packings became
// unstable at 0.56-0.84 of the single-contact dt (bench/stability_map.cpp,
// docs/stability.md).
inline constexpr double kPackingStabilityFactor = 0.5;
struct StabilityMargin {
  double omega_h = 0.0;  // w dt of the binding mode
  double contact_limit = 0.0;  // (w dt)_max of one contact at its damping ratio
  double limit = 0.0;    // the enforced one: kPackingStabilityFactor * contact_limit
  double zeta = 0.0;     // damping ratio of that mode
  double m_eff = 0.0;    // reduced mass of that pair
  bool tangential = false;
  double dt_max = 0.0;   // the largest dt this mode allows
};
StabilityMargin stability_margin(const ContactCoefficients& p, Scheme scheme, VerletVelocity vv,
                                 double m_min, double m_max, double dt);
// Throws gsr::Error::input (key "dt") if dt is above the limit of the binding mode.
void check_time_step(const ContactCoefficients& p, Scheme scheme, VerletVelocity vv, double m_min,
                     double m_max, double dt);

}  // namespace gsr::dem
