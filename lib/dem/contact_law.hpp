// The contact law between two discs (Kelvin-Voigt normal force, incremental tangential
// spring with a Coulomb cap). The physics is written out, step by step, in contact_law.cpp;
// its parts, the elastic normal laws among them, in contact_law_parts.hpp; this header
// holds its parameters, the per-contact record and the entry points.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/contact_law_parts.hpp"

namespace gsr::dem {

// How the viscous normal coefficient c (F_damp = -c v_n) of a pair is chosen.
enum class DampingModel {
  pair_ratio,     // c = 2 zeta sqrt(k_n m_eff): every pair has damping ratio zeta (zeta = 1: critical)
  lammps_single,  // c = m_eff gamma_n (LAMMPS gran/hooke): one rate gamma_n for all pairs
};

// Which normal force enters the Coulomb cap |f_t| <= mu f_n.
enum class CoulombNormal {
  total,    // |spring + dashpot| (after clipping if clipping is on); what LAMMPS does
  elastic,  // f(delta) only (k_n delta for the linear spring)
};

// Lever arm from a disc centre to the contact point; the order of LeverArms.
enum class LeverArm {
  overlap_midpoint,  // R - delta/2 for both discs: arms sum to the centre distance, so
                     // angular momentum is conserved to round-off by every contact
  radius,            // R (LAMMPS); leaves a torque imbalance of order delta * f_t per contact
};

// How the tangential spring integrates the tangential velocity v_t of the contact points
// over a step of length h (contact_law.cpp); the order of TangentialRules.
enum class TangentialSpring {
  rectangle,  // xi += h v_t(t+h): first order in h whenever a spring is loaded
  trapezoid,  // xi += h (v_t(t) + v_t(t+h)) / 2, v_t(t) kept per contact: second order
};

struct ContactCoefficients {
  double k_n = 0.0;  // normal stiffness
  double k_t = 0.0;  // tangential stiffness
  double mu = 0.5;   // Coulomb friction coefficient (static = dynamic)
  DampingModel damping = DampingModel::pair_ratio;
  double zeta = 1.0;     // damping ratio (pair_ratio)
  double gamma_n = 0.0;  // damping rate (lammps_single), F_damp = m_eff gamma_n v_n
  bool clip_normal = true;  // total normal force clipped at 0: no attraction
  CoulombNormal coulomb = CoulombNormal::total;
  LeverArm lever = LeverArm::overlap_midpoint;
  TangentialSpring tangential_spring = TangentialSpring::rectangle;
  std::uint8_t normal_law = 0;  // position in NormalLaws (contact_law_parts.hpp); 0 linear
  std::uint8_t tangential_law = 0;  // position in TangentialLaws; 0 the constant k_t

  // Throws gsr::Error::input naming the offending key (prefix "contact.").
  void validate() const;

  // Every parameter by name, for the model's artifact form (formats/engine_artifact.cpp):
  // v.value(name, member, units, description) for a number, v.option(name, member,
  // choices, description) for a switch (an enum or bool with `choices` values 0, 1, ...),
  // v.part(name, member, List{}, description) for a part of the law chosen from a list of
  // contact_law_parts.hpp: stored by the part's name, and only when it is not the list's
  // first (the default), so that the model of the default law has the bytes it has
  // without the part. A new parameter of the law is one line here.
  template <class V>
  void visit(V& v) {
    v.value("k_n", k_n, "force/length", "normal stiffness");
    v.value("k_t", k_t, "force/length", "tangential stiffness");
    v.value("mu", mu, "1", "Coulomb friction coefficient");
    v.value("damping_ratio", zeta, "1", "normal damping ratio of every pair (damping_model 0)");
    v.value("gamma_n", gamma_n, "1/time", "normal damping rate m_eff gamma_n (damping_model 1)");
    v.option("damping_model", damping, 2, "damping_model (0 per-pair ratio, 1 single rate)");
    v.option("clip_normal", clip_normal, 2, "clip_normal");
    v.option("coulomb_normal", coulomb, 2, "coulomb_normal (0 total, 1 elastic)");
    v.option("lever_arm", lever, static_cast<int>(LeverArms::size), "lever_arm (0 R - delta/2, 1 R)");
    v.part("tangential_spring", tangential_spring, TangentialRules{}, "the tangential spring's step rule");
    v.part("normal_law", normal_law, NormalLaws{}, "the elastic normal law");
    v.part("tangential_law", tangential_law, TangentialLaws{}, "the tangential spring's stiffness law");
  }

  // The law of the LAMMPS reference deck (pair gran/hooke/history, bench/lammps/in.rl):
  // gamma_n = 2 sqrt(k_n / m_eff_min), dashpot not clipped, Coulomb on |total|, arm R.
  static ContactCoefficients lammps_hooke_history(double k_n, double k_t, double mu,
                                            double m_eff_min);
};

// Reduced mass of a pair. A fixed grain is infinitely heavy, so a contact with a fixed
// grain has the mobile grain's mass (fixed-fixed pairs never interact).
double effective_mass(double m_i, bool fixed_i, double m_j, bool fixed_j);
// Normal viscous coefficient c of a pair of reduced mass m_eff.
double damping_coefficient(const ContactCoefficients& p, double m_eff);
// Damping ratio c / (2 sqrt(k_n m_eff)) of that pair.
double damping_ratio(const ContactCoefficients& p, double m_eff);

// The elastic normal force, its stiffness d/d delta, its energy and its dashpot by the law
// p.normal_law, for the evaluators that choose the law at run time (the contact loop
// chooses it at compile time).
double elastic_normal_force(const ContactCoefficients& p, double delta, double r_i, double r_j);
double normal_stiffness(const ContactCoefficients& p, double delta, double r_i, double r_j);
double elastic_energy(const ContactCoefficients& p, double delta, double r_i, double r_j);
// The dashpot coefficient at overlap delta of a pair of coefficient c, and its slope.
double normal_dashpot(const ContactCoefficients& p, double c, double delta, double r_i, double r_j);
double normal_dashpot_slope(const ContactCoefficients& p, double c, double delta, double r_i, double r_j);
// The tangential spring's stiffness k_t(delta) by the law p.tangential_law, and its slope.
double tangential_stiffness(const ContactCoefficients& p, double delta, double r_i, double r_j);
double tangential_stiffness_slope(const ContactCoefficients& p, double delta, double r_i, double r_j);

// One candidate pair of the neighbour list with its contact history. Ordered by (i, j),
// i < j. The history (tangential spring, sliding flag) lives as long as the discs touch.
struct ContactRecord {
  std::uint32_t i = 0, j = 0;
  double shift = 0.0;    // periodic image: separation is x_j - x_i + shift
  double damping = 0.0;  // normal viscous coefficient c of the pair
  // Tangential spring: the relative tangential displacement of the contact points, stored
  // as its signed length along the current tangent t = (-n_y, n_x). In 2D this IS the
  // spring vector s = xi t rotated into the current tangent line with its length kept
  // (contact_law.cpp); spring_vector() gives the vector.
  double xi = 0.0;
  // v_t of the last evaluation of this touching contact, the v_t(t) of the trapezoid rule.
  // Only the trapezoid law writes it (0 otherwise); it is 0 again when the contact opens.
  double vt_previous = 0.0;
  std::uint8_t touching = 0;
  std::uint8_t sliding = 0;
};

// The tangential spring as a vector, for a pair with unit normal n (from i to j).
inline void spring_vector(const ContactRecord& c, double nx, double ny, double& sx, double& sy) {
  sx = -ny * c.xi;
  sy = nx * c.xi;
}

// Outcome of one contact, for tests and diagnostics. f is the force on j (i gets -f).
struct ContactForce {
  double fx = 0.0, fy = 0.0;
  double torque_i = 0.0, torque_j = 0.0;
  double f_n = 0.0;  // normal force (after clipping)
  double f_t = 0.0;  // signed tangential force along t = (-n_y, n_x)
};

// The law for one touching pair. n = unit vector from i to j, delta = overlap >= 0,
// (dvx, dvy) = v_j - v_i, w = angular velocities, dt_inc = time over which the spring is
// advanced. Updates rec.xi and rec.sliding (and rec.vt_previous for the trapezoid law, which
// reads rec.touching: 0 marks the contact's first evaluation). rec.touching is left as it is.
ContactForce evaluate_contact(const ContactCoefficients& p, double nx, double ny, double delta,
                              double r_i, double r_j, double dvx, double dvy, double w_i,
                              double w_j, double dt_inc, ContactRecord& rec);

// Per-particle arrays the contact loop reads and writes.
struct ContactArrays {
  const double* x;
  const double* y;
  const double* vx;
  const double* vy;
  const double* w;
  const double* radius;
  double* fx;  // accumulated (not cleared here)
  double* fy;
  double* torque;
};

struct ContactEvents {
  std::size_t made = 0, broken = 0;  // touching flag changes
  std::size_t touching = 0, sliding = 0;
};

// Applies the law to every candidate pair in ascending (i, j) order, accumulating forces
// and torques; opens and closes contacts (history reset on opening). Throws
// gsr::Error::internal if two centres coincide.
void accumulate_contact_forces(const ContactCoefficients& p, std::vector<ContactRecord>& pairs,
                               const ContactArrays& a, double dt_inc, ContactEvents& ev);

}  // namespace gsr::dem
