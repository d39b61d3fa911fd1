// The parts of the contact law (contact_law.cpp states the physics) that every evaluator
// of contact forces shares: the engine's contact loop (on one pair, V = double, or two, an
// SSE2 vector) and its one-pair evaluate_contact, the static network of the responses, and
// the CVODE models of the cross-check. Each part is one pure function of its inputs, so an
// evaluator that calls it computes the part with the same operations in the same order.
//
// Given the unit normal n from i to j (each evaluator gets it from the separation in its
// own way) and the overlap delta:
//   lever_arm         the distance from a centre to the contact point;
//   contact_velocity  v_n (opening > 0) and v_t of the contact points, rotations included;
//   normal_spring     the elastic normal force k_n delta;
//   normal_force      the Kelvin-Voigt force k_n delta - c v_n, optionally clipped at 0;
//   contact_force     the force on j (i gets the opposite) and the torques on both discs
//                     of a contact with normal force f_n and signed tangential force f_t.
// The tangential spring's update and its Coulomb cap stay with each evaluator: the engine
// integrates the spring by a step rule, the static network freezes each contact's regime
// and the CVODE models integrate d xi/dt = v_t with root finding at every regime change.
#pragma once

#include <cstddef>

namespace gsr::dem {

// R - delta/2 (kMidpoint: the arms sum to |x_j - x_i|) or R.
template <bool kMidpoint, class V>
inline V lever_arm(V radius, V delta) {
  if constexpr (kMidpoint) return radius - 0.5 * delta;
  else return radius;
}

template <class V>
struct ContactVelocity {
  V vn, vt;  // relative velocity of j's contact point to i's, along n and t = (-n_y, n_x)
};

// (dvx, dvy) = v_j - v_i, w = angular velocities, a = lever arms.
template <class V>
inline ContactVelocity<V> contact_velocity(V nx, V ny, V a_i, V a_j, V dvx, V dvy, V w_i, V w_j) {
  const V tx = -ny, ty = nx;
  const V spin = a_i * w_i + a_j * w_j;
  const V vrx = dvx - spin * tx;
  const V vry = dvy - spin * ty;
  return {vrx * nx + vry * ny, vrx * tx + vry * ty};
}

// The elastic normal force of a linear spring.
template <class V>
inline V normal_spring(double k_n, V delta) {
  return k_n * delta;
}

// k_n delta - c v_n from the elastic part k_n delta; kClip: never below 0 (no attraction).
template <bool kClip, class V>
inline V normal_force(V elastic, V damping, V vn) {
  const V f = elastic - damping * vn;
  if constexpr (kClip) {
    const V zero{};
    return f < zero ? zero : f;
  } else {
    return f;
  }
}

template <class V>
struct PairForce {
  V fx, fy;              // on j; i gets -f
  V torque_i, torque_j;
};

// The normal part has no torque; f_t acts at the contact point, a_i n from centre i and
// -a_j n from centre j: (a_i n) x (-f_t t) = -a_i f_t and (-a_j n) x (f_t t) = -a_j f_t.
template <class V>
inline PairForce<V> contact_force(V f_n, V f_t, V nx, V ny, V a_i, V a_j) {
  const V tx = -ny, ty = nx;
  return {f_n * nx + f_t * tx, f_n * ny + f_t * ty, -a_i * f_t, -a_j * f_t};
}

// Adds one contact's force and torques to per-disc arrays (j gets f, i gets -f); the
// engine's loop sums in registers instead, see contact_law.cpp.
template <class Vec>
inline void add_pair_force(const PairForce<double>& f, std::size_t i, std::size_t j, Vec& fx, Vec& fy,
                           Vec& torque) {
  fx[j] += f.fx;
  fy[j] += f.fy;
  fx[i] -= f.fx;
  fy[i] -= f.fy;
  torque[i] += f.torque_i;
  torque[j] += f.torque_j;
}

}  // namespace gsr::dem
