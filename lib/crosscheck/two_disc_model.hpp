// Two free discs (no gravity, no walls) under the engine's contact law, written as a
// piecewise-smooth ODE for a reference integrator: the state vector, the contact regimes,
// and for each regime its right-hand side, the event functions whose zeros end it, and the
// regime that follows. Within a regime every formula is smooth (no clipping, no cap, no
// branch): the discontinuities of the law are exactly the regime changes, which the
// integrator must stop at (two_disc_cvode.cpp does it with CVODE's root finding).
//
// The law is dem/contact_law.cpp in continuous time (its rectangle rule with dt -> 0):
//   normal   f_n = k_n delta - c v_n, clipped at 0 (delta: overlap, v_n > 0 opening);
//   spring   dxi/dt = v_t while sticking, f_t = -k_t xi;
//   Coulomb  |f_t| <= mu f_n (f_n the total, clipped normal force); sliding holds
//            xi = s mu f_n / k_t with s = sign(xi), f_t = -s mu f_n;
//   arms     a = R - delta/2 (or R), torques -a f_t on both discs.
// Supported switches: clip_normal on and CoulombNormal::total (the project's model),
// either lever arm, either damping model.
#pragma once

#include <array>
#include <cstddef>

#include "dem/contact_law.hpp"

namespace gsr::crosscheck {

struct DiscState {
  double x = 0.0, y = 0.0, theta = 0.0, vx = 0.0, vy = 0.0, omega = 0.0;
};

// Initial condition at t = 0 and the law. Disc 0 plays the engine's i, disc 1 its j
// (the normal points from 0 to 1). A contact present at t = 0 starts with xi = 0.
struct TwoDiscSetup {
  dem::ContactCoefficients contact;
  double density = 1.0;  // 2D: m = density pi R^2, I = m R^2 / 2 (as dem/state.cpp)
  std::array<double, 2> radius{};
  std::array<DiscState, 2> disc{};

  // Throws gsr::Error::input for bad values and unsupported law switches.
  void validate() const;
};

// Regimes of the pair. "clipped": overlapping but k_n delta - c v_n <= 0, so no normal
// force and (Coulomb on the total force) no tangential force either: the spring is 0.
enum class Regime { apart, stick, slip, clipped };
const char* regime_name(Regime r);

struct Mode {
  Regime regime = Regime::apart;
  int slip_sign = 0;  // sign of xi while sliding (f_t = -slip_sign mu f_n)
};

// State vector: (x, y, theta, vx, vy, omega) of disc 0, the same of disc 1, then xi. The
// positions and angles are stored as displacements from their values at t = 0: an
// integrator's relative tolerance then bounds errors of the motion (overlaps of order
// 1e-3 R) rather than of where the pair happens to sit in space.
inline constexpr std::size_t kStateSize = 13;
inline constexpr std::size_t kXi = 12;
inline constexpr std::size_t state_index(std::size_t disc, std::size_t component) {
  return 6 * disc + component;
}

// Geometry and relative velocity of the pair at one state.
struct PairKinematics {
  double nx = 0.0, ny = 0.0;  // unit normal from disc 0 to disc 1; t = (-ny, nx)
  double distance = 0.0, delta = 0.0;
  double arm0 = 0.0, arm1 = 0.0;  // lever arms
  double vn = 0.0;        // normal relative velocity, > 0 opening
  double vt = 0.0;        // tangential velocity of the contact points (spins included)
  double vt_centres = 0.0;  // tangential relative velocity of the centres
  double damping = 0.0;   // the dashpot coefficient at delta (the normal law's)
  double fn_raw = 0.0;    // f(delta) - c v_n before clipping
};

class TwoDiscModel {
 public:
  // Event functions, always this many; those a regime does not use are the constant 1.
  //   0: delta (contact begins / ends)      1: k_n delta - c v_n (clipping begins / ends)
  //   2, 3: stick: mu' f_n -/+ k_t xi (spring reaches the cap with xi > 0 / xi < 0),
  //      mu' = mu (1 + kCapHysteresis), see two_disc_model.cpp
  //   2: slip: s v_t - mu f_n' / k_t (the free spring would grow slower than the cap:
  //      slip -> stick; see two_disc_model.cpp)
  static constexpr int kEvents = 4;
  static constexpr double kCapHysteresis = 1e-9;

  explicit TwoDiscModel(const TwoDiscSetup& setup);

  const TwoDiscSetup& setup() const { return setup_; }
  double mass(std::size_t d) const { return mass_[d]; }
  double inertia(std::size_t d) const { return inertia_[d]; }
  double reduced_mass() const { return m_eff_; }
  double damping() const { return damping_; }  // c of the pair

  // The initial state vector and its mode.
  std::array<double, kStateSize> initial_state() const;
  Mode initial_mode(double* y) const;
  // Between state vectors and disc states (positions made absolute again).
  DiscState disc_state(const double* y, std::size_t d) const;
  std::array<double, kStateSize> state_vector(const std::array<DiscState, 2>& discs,
                                              double xi) const;

  PairKinematics kinematics(const double* y) const;
  // Normal and tangential force (on disc 1 along n and t) in a mode.
  void contact_force(Mode m, const double* y, double& f_n, double& f_t) const;
  // The spring the engine would store in this mode (-f_t / k_t; 0 apart or clipped).
  double spring(Mode m, const double* y) const;

  void rhs(Mode m, const double* y, double* dydt) const;
  void events(Mode m, const double* y, double* g) const;
  // CVODE-style directions: +1 only rising zeros end the regime, -1 only falling ones.
  std::array<int, kEvents> event_directions(Mode m) const;
  // The mode after the events marked in fired (nonzero) were found at state y; may set
  // y[kXi] (the spring of a new stick phase).
  Mode transition(Mode m, const int* fired, double* y) const;

 private:
  Mode enter_contact(double* y) const;
  Mode enter_stick(double xi, double* y) const;
  // d f_n / dt in a pushing regime at kinematics k.
  double normal_force_rate(const PairKinematics& k) const;

  TwoDiscSetup setup_;
  std::array<double, 2> mass_{}, inertia_{};
  double m_eff_ = 0.0, damping_ = 0.0;
};

}  // namespace gsr::crosscheck
