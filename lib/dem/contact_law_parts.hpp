// The parts of the contact law (contact_law.cpp states the physics) that every evaluator
// of contact forces shares: the engine's contact loop (on one pair, V = double, or two, an
// SSE2 vector) and its one-pair evaluate_contact, the static network of the responses, and
// the CVODE models of the cross-check. Each part is one pure function of its inputs, so an
// evaluator that calls it computes the part with the same operations in the same order.
//
//   pair_geometry     the distance, unit normal and overlap of a pair from its separation
//                     (every evaluator's one form);
//   LeverArms         the distance from a centre to the contact point (lever_arm: the
//                     choice made at run time);
//   TangentialRules   the engine's step rules for the tangential spring;
//   TangentialLaws    the tangential spring's stiffness k_t(delta) and its slope, one type
//                     per law (the key contact.tangential_law names it);
//   coulomb_spring    the spring force -k_t xi with the Coulomb cap: force, slip and the
//                     spring kept;
//   contact_velocity  v_n (opening > 0) and v_t of the contact points, rotations included;
//   NormalLaws        the elastic normal force f(delta), its stiffness df/d delta, its
//                     energy and its dashpot, one type per law (the key
//                     contact.normal_law names it);
//   ComposedLaw       one law as the composition of its parts, for the contact loop;
//   normal_force      the Kelvin-Voigt force f(delta) - c v_n, optionally clipped at 0;
//   contact_force     the force on j (i gets the opposite) and the torques on both discs
//                     of a contact with normal force f_n and signed tangential force f_t.
// How the spring evolves stays with each evaluator: the engine advances it by a step
// rule, the static network freezes each contact's regime, and the CVODE models integrate
// d xi/dt = v_t with root finding at every regime change.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

#include "dem/law_values.hpp"

namespace gsr::dem {

template <class V>
struct PairGeometry {
  V distance;   // |x_j - x_i|
  V nx, ny;     // unit normal from i to j
  V delta;      // overlap R_i + R_j - distance (> 0 touching)
};

// The pair kinematics of every evaluator, from the separation (dx, dy) = x_j - x_i (+ the
// periodic shift): n = separation times the reciprocal of the distance (one division per
// pair, which the contact loop runs packed, off its chain of dependent operations), and
// delta = (R_i + R_j) - distance. For V = double (one pair) or Pack (two): the same bits
// either way. Throws nothing: a caller that needs distance > 0 checks it.
template <class V>
inline PairGeometry<V> pair_geometry(V dx, V dy, V r_i, V r_j) {
  PairGeometry<V> g;
  g.distance = square_root(dx * dx + dy * dy);
  const V inv_distance = 1.0 / g.distance;
  g.nx = dx * inv_distance;
  g.ny = dy * inv_distance;
  g.delta = (r_i + r_j) - g.distance;
  return g;
}

// The lever arm from a centre to the contact point, as a part of a law (ContactCoefficients::
// lever, in the enum's order): R - delta/2 (the arms sum to |x_j - x_i|) or R.
struct MidpointArm {
  static constexpr double slope = -0.5;  // d arm / d delta, for the static Jacobian
  template <class V>
  static V of(V radius, V delta) {
    return radius - 0.5 * delta;
  }
};
struct RadiusArm {
  static constexpr double slope = 0.0;
  template <class V>
  static V of(V radius, V) {
    return radius;
  }
};
// The same with the choice made at run time (the evaluators outside the contact loop).
inline double lever_arm(bool midpoint, double radius, double delta) {
  return midpoint ? MidpointArm::of(radius, delta) : RadiusArm::of(radius, delta);
}
inline double lever_arm_slope(bool midpoint) { return midpoint ? MidpointArm::slope : RadiusArm::slope; }

// The update of the tangential spring over a step h from the tangential velocity v_t of
// this evaluation (ContactCoefficients::tangential_spring, in the enum's order); contact_law.cpp
// states both rules. keeps_velocity: the rule reads v_t(t), which the record then keeps.
struct RectangleRule {
  static constexpr std::string_view name = "rectangle";
  static constexpr bool keeps_velocity = false;
  template <class V>
  static V advance(V xi, V vt, V, V, double h) {
    return xi + vt * h;
  }
};
struct TrapezoidRule {
  static constexpr std::string_view name = "trapezoid";
  static constexpr bool keeps_velocity = true;
  // touched: 1 if the record touched before this evaluation, else 0 (a first evaluation
  // takes v_t(t) = v_t, and (v_t + v_t) (h/2) = v_t h exactly: the rectangle's bits).
  template <class V>
  static V advance(V xi, V vt, V vt_previous, V touched, double h) {
    const V vt_start = touched != splat<V>(0.0) ? vt_previous : vt;
    return xi + (vt_start + vt) * (0.5 * h);
  }
};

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

// The elastic normal laws. Each is a type with
//   name                           its value of the key contact.normal_law;
//   force(k_n, delta, r_i, r_j)    the elastic normal force, for V = double or Pack, and
//                                  for any delta (the contact loop evaluates pairs that
//                                  do not touch and drops the result; the static network
//                                  lets a contact of its fixed network go into tension);
//   stiffness(k_n, delta, r_i, r_j)  d force / d delta (the static network's Jacobian, the
//                                  rate of the normal force at a CVODE event);
//   energy(k_n, delta, r_i, r_j)   the elastic energy, the integral of force from 0;
//   dashpot(c, delta, r_i, r_j)    the dashpot coefficient at overlap delta of a pair
//                                  whose coefficient is c at stiffness k_n:
//                                  c sqrt(stiffness / k_n), so that the pair keeps its
//                                  damping ratio at every overlap (for V as force);
//   dashpot_slope(c, delta, r_i, r_j)  its d / d delta (the CVODE event rates).
// k_n is the law's stiffness scale (contact.kappa times the pressure). The time step is
// set from k_n as the linear law's t_c: a law whose stiffness exceeds k_n at the overlaps
// a scene reaches needs more steps per contact time. tests/dem/test_normal_laws.cpp checks
// stiffness, energy and dashpot against force for every law of the list.
struct LinearSpring {
  static constexpr std::string_view name = "linear";
  template <class V>
  static V force(double k_n, V delta, V, V) {
    return k_n * delta;
  }
  static double stiffness(double k_n, double, double, double) { return k_n; }
  static double energy(double k_n, double delta, double, double) { return 0.5 * k_n * delta * delta; }
  template <class V>
  static V dashpot(V c, V, V, V) {
    return c;
  }
  static double dashpot_slope(double, double, double, double) { return 0.0; }
};

// Hertz's f ~ delta^(3/2), the overlap measured in the pair's size s = R_i + R_j (the
// "Hertzian discs" of the jamming literature): f = k_n delta sqrt(|delta| / s), odd in
// delta. Its stiffness 1.5 k_n sqrt(delta / s) stays below k_n up to delta = 0.44 s, so
// the time step of the linear law's t_c is on the safe side. Its dashpot grows as
// delta^(1/4) (as in Tsuji, Tanaka and Ishida 1992): a restitution independent of the
// impact speed, and no contact over- or underdamped at small overlaps.
struct HertzSpring {
  static constexpr std::string_view name = "hertz";
  template <class V>
  static V force(double k_n, V delta, V r_i, V r_j) {
    return k_n * delta * square_root(abs_of(delta) / (r_i + r_j));
  }
  static double stiffness(double k_n, double delta, double r_i, double r_j) {
    return 1.5 * k_n * square_root(abs_of(delta) / (r_i + r_j));
  }
  static double energy(double k_n, double delta, double r_i, double r_j) {
    return 0.4 * delta * force(k_n, delta, r_i, r_j);
  }
  template <class V>
  static V dashpot(V c, V delta, V r_i, V r_j) {
    return c * square_root(1.5 * square_root(abs_of(delta) / (r_i + r_j)));
  }
  // c sqrt(1.5) (|delta| / s)^(1/4) has the slope c sqrt(1.5) / (4 s) (|delta| / s)^(-3/4):
  // +infinity at the touch (delta = +0), where the dashpot force rises at an unbounded
  // rate, which is what decides that a closing contact sticks (two_disc_model.cpp).
  static double dashpot_slope(double c, double delta, double r_i, double r_j) {
    const double s = r_i + r_j, q = square_root(square_root(abs_of(delta) / s));
    return std::copysign(c * square_root(1.5) / (4.0 * s * q * q * q), delta);
  }
};

// The tangential spring's laws: f_t = -k_t(delta) xi for a spring xi, capped by Coulomb
// (coulomb_spring). Each is a type with
//   name                            its value of the key contact.tangential_law;
//   stiffness(k_t, delta, r_i, r_j)   k_t(delta), for V = double or Pack;
//   stiffness_slope(k_t, delta, r_i, r_j)  its d / d delta (the static network's Jacobian);
//   constant                        k_t(delta) = k_t (the contact loop then needs no delta).
// k_t is the law's stiffness scale (k_t / k_n of the workflow times k_n).
struct LinearTangential {
  static constexpr std::string_view name = "linear";
  static constexpr bool constant = true;
  template <class V>
  static V stiffness(double k_t, V, V, V) {
    return splat<V>(k_t);
  }
  static double stiffness_slope(double, double, double, double) { return 0.0; }
};

// Mindlin's tangential stiffness, the partner of HertzSpring: it grows with the contact's
// size as the Hertz stiffness does, k_t(delta) = 1.5 k_t sqrt(|delta| / s), s = R_i + R_j,
// so that k_t(delta) / k_n(delta) = k_t / k_n at every overlap. The spring is the stored
// displacement xi (f_t = -k_t(delta) xi, no rescaling of xi when delta changes).
struct MindlinTangential {
  static constexpr std::string_view name = "mindlin";
  static constexpr bool constant = false;
  template <class V>
  static V stiffness(double k_t, V delta, V r_i, V r_j) {
    return (1.5 * k_t) * square_root(abs_of(delta) / (r_i + r_j));
  }
  // 0.75 k_t / (s sqrt(|delta| / s)), odd in delta: +infinity at the touch.
  static double stiffness_slope(double k_t, double delta, double r_i, double r_j) {
    const double s = r_i + r_j;
    return std::copysign(0.75 * k_t / (s * square_root(abs_of(delta) / s)), delta);
  }
};

template <class... Laws>
struct LawList {
  static constexpr std::size_t size = sizeof...(Laws);
};

// The laws by index: ContactCoefficients::normal_law is the position in this list (0, the
// default, is kept out of artifacts, so the first entry stays the linear spring).
using NormalLaws = LawList<LinearSpring, HertzSpring>;
using LeverArms = LawList<MidpointArm, RadiusArm>;
using TangentialRules = LawList<RectangleRule, TrapezoidRule>;
// ContactCoefficients::tangential_law is the position in this list (0, the default, is kept out
// of artifacts).
using TangentialLaws = LawList<LinearTangential, MindlinTangential>;

// f.template operator()<Part>() for the part at `index` of a LawList. An index past the
// list calls nothing (and returns a value-initialised result): ContactCoefficients::validate
// and the model's reader refuse such an index before any force is computed.
template <class F, class... Laws>
decltype(auto) with_law(LawList<Laws...>, std::uint8_t index, F&& f) {
  using First = std::tuple_element_t<0, std::tuple<Laws...>>;
  using Result = decltype(f.template operator()<First>());
  std::uint8_t k = 0;
  if constexpr (std::is_void_v<Result>) {
    (void)((k++ == index ? (f.template operator()<Laws>(), true) : false) || ...);
  } else {
    Result r{};
    (void)((k++ == index ? (r = f.template operator()<Laws>(), true) : false) || ...);
    return r;
  }
}
template <class F>
decltype(auto) with_normal_law(std::uint8_t index, F&& f) {
  return with_law(NormalLaws{}, index, std::forward<F>(f));
}
template <class F>
decltype(auto) with_tangential_law(std::uint8_t index, F&& f) {
  return with_law(TangentialLaws{}, index, std::forward<F>(f));
}

// A contact law composed of its parts: the normal law, the tangential spring's law and
// its step rule, the lever arm, whether the total normal force is clipped at 0 and whether
// the Coulomb cap takes the total normal force (else the elastic one). contact_law.cpp
// evaluates it.
template <class Normal, class TangentialLaw, class Tangential, class Arm, bool kClip, bool kCapOnTotal>
struct ComposedLaw {
  using normal = Normal;
  using tangential_law = TangentialLaw;
  using tangential = Tangential;
  using arm = Arm;
  static constexpr bool clip = kClip;
  static constexpr bool cap_on_total = kCapOnTotal;
};

// The name of the part at `index` of a list, or an empty view past the end.
template <class List>
std::string_view part_name(List list, std::uint8_t index) {
  return with_law(list, index, []<class Part>() { return Part::name; });
}

// The position of the part called `name` in a list, or nothing for an unknown name.
template <class List>
std::optional<std::uint8_t> part_index(List list, std::string_view name) {
  for (std::uint8_t k = 0; k < List::size; ++k)
    if (part_name(list, k) == name) return k;
  return std::nullopt;
}

// "linear, hertz": the names of a list, for error messages.
template <class List>
std::string part_names(List list) {
  std::string names;
  for (std::uint8_t k = 0; k < List::size; ++k) names += (k ? ", " : "") + std::string(part_name(list, k));
  return names;
}

inline std::string_view normal_law_name(std::uint8_t index) { return part_name(NormalLaws{}, index); }
inline std::optional<std::uint8_t> normal_law_index(std::string_view name) { return part_index(NormalLaws{}, name); }
inline std::string normal_law_names() { return part_names(NormalLaws{}); }

// f(delta) - c v_n from the elastic part f(delta); kClip: never below 0 (no attraction).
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
struct CappedSpring {
  V f_t;                        // the tangential force, |f_t| <= cap
  V xi;                         // the spring kept: xi, or shortened to |xi| = cap / k on slip
  decltype(V{} < V{}) slip;     // the contact slides (bool, or a lane mask)
};

// The tangential spring's force -k xi for stiffness k = k_t(delta) with the Coulomb cap
// |f_t| <= cap = mu f_n: beyond it the contact slides, the force is the cap with the
// spring's sign and the spring is truncated so that -k xi is that force.
template <class V>
inline CappedSpring<V> coulomb_spring(V k, V xi, V cap) {
  CappedSpring<V> r;
  const V trial = -k * xi;
  r.slip = abs_of(trial) > cap;
  r.f_t = min_of(max_of(trial, -cap), cap);
  r.xi = r.slip ? -r.f_t / k : xi;
  return r;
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
