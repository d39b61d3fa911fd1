// The contact law of the engine (Atman et al. 2005, "Simulation model and parameters").
//
// Two discs i < j with centres x_i, x_j, radii R_i, R_j touch when the overlap
//   delta = R_i + R_j - |x_j - x_i|  >=  0.
// n = (x_j - x_i)/|x_j - x_i| points from i to j, t = (-n_y, n_x). All forces below are
// the force on j; i receives the opposite force (Newton's third law, exactly).
//
// Normal force (Kelvin-Voigt):  f_n = f(delta) - c v_n,  v_n = (v_rel . n) > 0 opening,
//   f the elastic law contact.normal_law (NormalLaws, contact_law_parts.hpp): by default
//   the linear spring f = k_n delta, the paper's law. A law other than the linear one
//   also scales c with its stiffness (the law's dashpot), keeping the damping ratio.
//   c = 2 zeta sqrt(k_n m_eff) by default (every pair has damping ratio zeta; zeta = 1 is
//   the paper's "critical damping"), or c = m_eff gamma_n (LAMMPS, one rate for all pairs).
//   m_eff = m_i m_j / (m_i + m_j); with a fixed grain m_eff = mass of the mobile grain.
//   Clipping (default on): the TOTAL normal force is clipped at 0, so a contact never
//   attracts; the dashpot may still reduce the repulsion. A consequence: an unloading
//   contact stops pushing when f(delta) = c v_n, before delta returns to 0, and the
//   discs then separate freely. With clipping off (LAMMPS deck) the linear
//   spring-dashpot acts until delta = 0 and may pull at the end of a collision.
//
// Tangential force: an incremental spring f_t = -k_t s, k_t = k_t(delta) the law
//   contact.tangential_law (TangentialLaws; by default the constant k_t), where s is the
//   stored relative
//   tangential displacement of the contact points. Each evaluation
//     1. rotates s into the current tangent line: its normal component is removed and its
//        length restored (the contact pair rotated rigidly, the spring goes with it).
//        In 2D, with s = xi t, this keeps the signed length xi and takes the new t (the
//        rotation in one step is far below 90 degrees): the record stores xi only, and
//        the rotation costs nothing;
//     2. adds v_t dt, v_t = tangential relative velocity of the contact points, including
//        the rotations: v_rel = v_j - v_i - (a_i w_i + a_j w_j) t with lever arms a;
//     3. applies Coulomb (coulomb_spring): if |k_t s| > mu f_n the contact slides, the force
//        is mu f_n along -s and the spring is truncated to |s| = mu f_n / k_t (sliding flag
//        set).
//   f_n in the cap is the total normal force (default, as LAMMPS) or f(delta).
//   No tangential dashpot. Static and dynamic friction coefficients are the same (mu).
//
// Torques: the contact force acts at the contact point, a_i n from centre i and -a_j n
//   from centre j; a = R - delta/2 (default: the arms sum to |x_j - x_i|, so each contact
//   conserves angular momentum to round-off) or a = R (LAMMPS).
//
// The spring integration (ContactCoefficients::tangential_spring), with v_t(t+h) the velocity of
// this force evaluation (the predicted one for Gear, see integrator.cpp):
//   rectangle (default): s(t+h) = s(t) + h v_t(t+h), first order in h;
//   trapezoid:           s(t+h) = s(t) + h (v_t(t) + v_t(t+h)) / 2, second order, with
//     v_t(t) the v_t of the contact's previous evaluation (ContactRecord::vt_previous).
//     At a contact's first evaluation (the record not yet touching) v_t(t) = v_t(t+h): the
//     rectangle rule for that one step, as no earlier velocity belongs to the contact; its
//     error is that of the instant of closing inside the step, O(h) in the spring either
//     way. After a Coulomb slip v_t(t) is the slipping evaluation's v_t: the truncation
//     resets the spring, not the velocity of the contact points, whose integral the next
//     step adds. With dt_inc = 0 (a force read without advancing) both rules add nothing.
#include "dem/contact_law.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "core/error.hpp"

namespace gsr::dem {

namespace {

// The parameters of the law shared by all pairs, as plain values (the per-pair inputs are
// arguments): the law is a pure function, so that the contact loop can evaluate it on two
// pairs at once.
struct LawConstants {
  double k_n, k_t, mu;
};

// The law is written once for a value type V (dem/law_values.hpp): double for one pair,
// Pack for two.

template <class V>
struct LawResult {
  V fx, fy;              // force on j (i gets -f)
  V torque_i, torque_j;
  V f_n, f_t;            // normal force (after clipping), signed tangential force
  V xi;                  // the spring after this evaluation
  V vt;                  // tangential relative velocity of the contact points
  decltype(V{} < V{}) slip;  // the contact slides (bool, or a lane mask)
};

// The law for one touching pair (or two), in two halves so that the contact loop can run
// them in passes of their own (two short chains of dependent operations overlap better
// than one long one); inlined into the loops below. The law's parts and switches are one
// template argument, a ComposedLaw (contact_law_parts.hpp), so the hot loop carries no
// test for them, and every choice is a select, not a branch.
template <class V>
struct NormalPart {
  V a_i, a_j;      // lever arms
  V fn, fn_elastic;
  V xi;            // the spring advanced by this step, before the Coulomb cap
  V vt;            // tangential relative velocity of the contact points
  V k_t;           // the tangential spring's stiffness k_t(delta)
};

// Lever arms, relative velocity, normal force, the advanced spring. vt_previous and
// touched (1 if the record was touching before this evaluation, else 0) are read by a
// tangential rule that keeps v_t (the trapezoid) only.
template <class V, class Law>
inline NormalPart<V> contact_law_normal(const LawConstants& p, V nx, V ny, V delta, V r_i,
                                        V r_j, V dvx, V dvy, V w_i, V w_j, V damping, V xi,
                                        V vt_previous, V touched, double dt_inc) {
  NormalPart<V> h;

  // Lever arms, the relative velocity of the contact points, the normal force
  // (contact_law_parts.hpp).
  h.a_i = Law::arm::of(r_i, delta);
  h.a_j = Law::arm::of(r_j, delta);
  const ContactVelocity<V> v = contact_velocity(nx, ny, h.a_i, h.a_j, dvx, dvy, w_i, w_j);
  h.fn_elastic = Law::normal::force(p.k_n, delta, r_i, r_j);
  h.fn = normal_force<Law::clip>(h.fn_elastic, Law::normal::dashpot(damping, delta, r_i, r_j), v.vn);

  // The stored spring follows the tangent line of the rotated pair (xi along the new t,
  // length kept), then advances by the tangential relative displacement of this step.
  h.vt = v.vt;
  h.xi = Law::tangential::advance(xi, v.vt, vt_previous, touched, dt_inc);
  h.k_t = Law::tangential_law::stiffness(p.k_t, delta, r_i, r_j);
  return h;
}

// The Coulomb cap, the forces and torques.
template <class V, class Law>
inline LawResult<V> contact_law_tangential(const LawConstants& p, V nx, V ny,
                                           const NormalPart<V>& h) {
  LawResult<V> f;

  // The spring force with the Coulomb cap (slip truncates the spring).
  const V fn_cap = Law::cap_on_total ? abs_of(h.fn) : h.fn_elastic;
  const CappedSpring<V> spring = coulomb_spring(h.k_t, h.xi, p.mu * fn_cap);
  const V ft = spring.f_t;
  f.slip = spring.slip;
  f.xi = spring.xi;

  // Total force on j and the torques on both discs.
  const PairForce<V> pf = contact_force(h.fn, ft, nx, ny, h.a_i, h.a_j);
  f.fx = pf.fx;
  f.fy = pf.fy;
  f.torque_i = pf.torque_i;
  f.torque_j = pf.torque_j;
  f.f_n = h.fn;
  f.f_t = ft;
  f.vt = h.vt;
  return f;
}

template <class V, class Law>
inline LawResult<V> contact_law(const LawConstants& p, V nx, V ny, V delta, V r_i, V r_j,
                                V dvx, V dvy, V w_i, V w_j, V damping, V xi, V vt_previous,
                                V touched, double dt_inc) {
  const NormalPart<V> h = contact_law_normal<V, Law>(p, nx, ny, delta, r_i, r_j, dvx, dvy, w_i,
                                                     w_j, damping, xi, vt_previous, touched, dt_inc);
  return contact_law_tangential<V, Law>(p, nx, ny, h);
}

LawConstants law_constants(const ContactCoefficients& p) { return {p.k_n, p.k_t, p.mu}; }

}  // namespace

void ContactCoefficients::validate() const {
  auto bad = [](const std::string& key, double v, const std::string& expected) {
    throw Error::input("invalid contact parameter",
                       {"", "contact." + key, std::to_string(v), expected});
  };
  if (!(k_n > 0.0) || !std::isfinite(k_n)) bad("k_n", k_n, "a finite value > 0");
  if (!(k_t >= 0.0) || !std::isfinite(k_t)) bad("k_t", k_t, "a finite value >= 0");
  if (!(mu >= 0.0) || !std::isfinite(mu)) bad("mu", mu, "a finite value >= 0");
  if (damping == DampingModel::pair_ratio && (!(zeta >= 0.0) || !std::isfinite(zeta)))
    bad("zeta", zeta, "a finite damping ratio >= 0");
  if (damping == DampingModel::lammps_single && (!(gamma_n >= 0.0) || !std::isfinite(gamma_n)))
    bad("gamma_n", gamma_n, "a finite damping rate >= 0");
  if (tangential_law >= TangentialLaws::size)
    throw Error::input("invalid contact parameter",
                       {"", "contact.tangential_law", std::to_string(tangential_law),
                        "a position in TangentialLaws (" + part_names(TangentialLaws{}) + "), below " +
                            std::to_string(TangentialLaws::size)});
  if (normal_law >= NormalLaws::size)
    throw Error::input("invalid contact parameter",
                       {"", "contact.normal_law", std::to_string(normal_law),
                        "a position in NormalLaws (" + normal_law_names() + "), below " +
                            std::to_string(NormalLaws::size)});
}

ContactCoefficients ContactCoefficients::lammps_hooke_history(double k_n, double k_t, double mu,
                                                  double m_eff_min) {
  ContactCoefficients p;
  p.k_n = k_n;
  p.k_t = k_t;
  p.mu = mu;
  p.damping = DampingModel::lammps_single;
  p.gamma_n = 2.0 * std::sqrt(k_n / m_eff_min);
  p.clip_normal = false;
  p.coulomb = CoulombNormal::total;
  p.lever = LeverArm::radius;
  return p;
}

double effective_mass(double m_i, bool fixed_i, double m_j, bool fixed_j) {
  if (fixed_i) return m_j;
  if (fixed_j) return m_i;
  return m_i * m_j / (m_i + m_j);
}

double damping_coefficient(const ContactCoefficients& p, double m_eff) {
  if (p.damping == DampingModel::lammps_single) return m_eff * p.gamma_n;
  return 2.0 * p.zeta * std::sqrt(p.k_n * m_eff);
}

double damping_ratio(const ContactCoefficients& p, double m_eff) {
  return damping_coefficient(p, m_eff) / (2.0 * std::sqrt(p.k_n * m_eff));
}

double elastic_normal_force(const ContactCoefficients& p, double delta, double r_i, double r_j) {
  return with_normal_law(p.normal_law, [&]<class Law>() { return Law::force(p.k_n, delta, r_i, r_j); });
}

double normal_stiffness(const ContactCoefficients& p, double delta, double r_i, double r_j) {
  return with_normal_law(p.normal_law, [&]<class Law>() { return Law::stiffness(p.k_n, delta, r_i, r_j); });
}

double elastic_energy(const ContactCoefficients& p, double delta, double r_i, double r_j) {
  return with_normal_law(p.normal_law, [&]<class Law>() { return Law::energy(p.k_n, delta, r_i, r_j); });
}

double normal_dashpot(const ContactCoefficients& p, double c, double delta, double r_i, double r_j) {
  return with_normal_law(p.normal_law, [&]<class Law>() { return Law::dashpot(c, delta, r_i, r_j); });
}

double tangential_stiffness(const ContactCoefficients& p, double delta, double r_i, double r_j) {
  return with_tangential_law(p.tangential_law, [&]<class Law>() { return Law::stiffness(p.k_t, delta, r_i, r_j); });
}

double tangential_stiffness_slope(const ContactCoefficients& p, double delta, double r_i, double r_j) {
  return with_tangential_law(p.tangential_law,
                             [&]<class Law>() { return Law::stiffness_slope(p.k_t, delta, r_i, r_j); });
}

double normal_dashpot_slope(const ContactCoefficients& p, double c, double delta, double r_i, double r_j) {
  return with_normal_law(p.normal_law, [&]<class Law>() { return Law::dashpot_slope(c, delta, r_i, r_j); });
}

namespace {

// f.template operator()<b...>() for run-time flags b..., one instantiation per combination.
template <bool... kFlags, class F>
decltype(auto) with_flags(F&& f) {
  return f.template operator()<kFlags...>();
}
template <bool... kFlags, class F, class... Flags>
decltype(auto) with_flags(F&& f, bool first, Flags... rest) {
  if (first) return with_flags<kFlags..., true>(f, rest...);
  return with_flags<kFlags..., false>(f, rest...);
}

// Calls f.template operator()<Law>() with Law the ComposedLaw of p's parts and switches:
// one instantiation of the contact loop per combination. The other
// evaluators of the law need no switch for the tangential spring: the static network
// (response/static_network.cpp) solves at rest, where v_t = 0 and both rules add nothing;
// the CVODE models (crosscheck/packing_model.cpp, two_disc_model.cpp) integrate
// d xi/dt = v_t exactly, the continuous-time law both rules approximate.
template <class F>
decltype(auto) with_law_switches(const ContactCoefficients& p, F&& f) {
  return with_law(NormalLaws{}, p.normal_law, [&]<class Normal>() {
    return with_law(TangentialLaws{}, p.tangential_law, [&]<class Spring>() {
      return with_law(TangentialRules{}, static_cast<std::uint8_t>(p.tangential_spring), [&]<class Rule>() {
        return with_law(LeverArms{}, static_cast<std::uint8_t>(p.lever), [&]<class Arm>() {
          return with_flags(
              [&]<bool kClip, bool kCapOnTotal>() {
                return f.template operator()<ComposedLaw<Normal, Spring, Rule, Arm, kClip, kCapOnTotal>>();
              },
              p.clip_normal, p.coulomb == CoulombNormal::total);
        });
      });
    });
  });
}

template <class Law>
void accumulate(const ContactCoefficients& p, std::vector<ContactRecord>& pairs, const ContactArrays& a,
                double dt_inc, ContactEvents& ev);

}  // namespace

ContactForce evaluate_contact(const ContactCoefficients& p, double nx, double ny, double delta,
                              double r_i, double r_j, double dvx, double dvy, double w_i,
                              double w_j, double dt_inc, ContactRecord& rec) {
  const double touched = rec.touching ? 1.0 : 0.0;
  const LawResult<double> r =
      with_law_switches(p, [&]<class Law>() {
        return contact_law<double, Law>(
            law_constants(p), nx, ny, delta, r_i, r_j, dvx, dvy, w_i, w_j, rec.damping, rec.xi,
            rec.vt_previous, touched, dt_inc);
      });
  rec.xi = r.xi;
  rec.sliding = r.slip ? 1 : 0;
  if (p.tangential_spring == TangentialSpring::trapezoid) rec.vt_previous = r.vt;
  return {r.fx, r.fy, r.torque_i, r.torque_j, r.f_n, r.f_t};
}

void accumulate_contact_forces(const ContactCoefficients& p, std::vector<ContactRecord>& pairs,
                               const ContactArrays& a, double dt_inc, ContactEvents& ev) {
  with_law_switches(p, [&]<class Law>() {
    accumulate<Law>(p, pairs, a, dt_inc, ev);
  });
}

namespace {

// Two pairs at a time, in SSE2 registers (the x86-64 baseline, so no run-time dispatch).
// The pairs are taken in blocks whose work arrays stay in the L1 cache, each block in
// four passes:
//   1. the pair kinematics (pair_geometry: packed sqrt and division, whose long latencies
//      are thus off the law's chain of operations) and whether the pair is apart;
//   2a. the normal half of the law on every pair of the block, touching or not (pass 3
//      ignores the results of a pair that does not touch), into the block's arrays;
//   2b. the tangential half (Coulomb cap, forces, torques);
//   3. in (i, j) order: contacts open and close, springs are stored, forces summed.
// Every pair sees the same operations in the same order as in a pair-by-pair loop, and the
// sums run in the same order: the same bits (tests/dem/test_contact_law.cpp checks it
// against a plain pair-by-pair loop). docs/dem-engine.md ("Performance") has its cost and
// the variants that measure slower.
constexpr std::size_t kBlock = 128;

struct alignas(16) BlockArrays {
  double nx[kBlock], ny[kBlock], delta[kBlock], d[kBlock];                 // pass 1
  // passes 2a -> 2b: fx, fy hold f_n and k_n delta, t_i, t_j the lever arms, xi the
  // advanced spring; after 2b the forces, torques and capped spring
  double fx[kBlock], fy[kBlock], t_i[kBlock], t_j[kBlock], xi[kBlock];
  std::uint8_t apart[kBlock], slip[kBlock];                                // 1, 2b
  double vt[kBlock];  // 2a -> 3, the trapezoid rule's v_t to keep
  double kt[kBlock];  // 2a -> 2b, k_t(delta) of a tangential law that is not constant
};

// Loads and stores of one lane (V = double) or two (V = Pack) from lane-consecutive data.
template <class V>
constexpr int kLanes = sizeof(V) / sizeof(double);
template <class V> V gather(const double* a, const std::uint32_t* idx);
template <> inline double gather<double>(const double* a, const std::uint32_t* idx) { return a[idx[0]]; }
template <> inline Pack gather<Pack>(const double* a, const std::uint32_t* idx) {
  return Pack{a[idx[0]], a[idx[1]]};
}
template <class V> V load(const double* v) {
  V x;
  std::memcpy(&x, v, sizeof x);
  return x;
}
template <class V> void store(double* v, V x) { std::memcpy(v, &x, sizeof x); }
// One 0/1 byte per lane of a comparison's result.
inline void store_flags(std::uint8_t* out, bool m) { out[0] = m ? 1 : 0; }
inline void store_flags(std::uint8_t* out, PackBits m) {
  out[0] = m[0] != 0 ? 1 : 0;
  out[1] = m[1] != 0 ? 1 : 0;
}

// Pass 1 for the kLanes<V> pairs rec[0..], into the block's arrays at k.
template <class V>
inline void kinematics(const ContactArrays& a, const ContactRecord* rec, BlockArrays& b,
                       std::size_t k) {
  std::uint32_t ii[kLanes<V>], jj[kLanes<V>];
  double shift[kLanes<V>];
  for (int l = 0; l < kLanes<V>; ++l) {
    ii[l] = rec[l].i;
    jj[l] = rec[l].j;
    shift[l] = rec[l].shift;
  }
  const V dx = gather<V>(a.x, jj) - gather<V>(a.x, ii) + load<V>(shift);
  const V dy = gather<V>(a.y, jj) - gather<V>(a.y, ii);
  const V r_i = gather<V>(a.radius, ii), r_j = gather<V>(a.radius, jj);
  const PairGeometry<V> g = pair_geometry(dx, dy, r_i, r_j);
  const V rsum = r_i + r_j;
  store_flags(b.apart + k, dx * dx + dy * dy > rsum * rsum);
  store<V>(b.nx + k, g.nx);
  store<V>(b.ny + k, g.ny);
  store<V>(b.delta + k, g.delta);
  store<V>(b.d + k, g.distance);
}

// Pass 2a for the kLanes<V> pairs rec[0..], into the block's arrays at k.
template <class V, class Law>
inline void law_normal_on_pairs(const LawConstants& law, const ContactArrays& a,
                                const ContactRecord* rec, BlockArrays& b, std::size_t k,
                                double dt_inc) {
  std::uint32_t ii[kLanes<V>], jj[kLanes<V>];
  double damping[kLanes<V>], xi[kLanes<V>];
  double vt_previous[kLanes<V>] = {}, touched[kLanes<V>] = {};  // read by the trapezoid only
  for (int l = 0; l < kLanes<V>; ++l) {
    ii[l] = rec[l].i;
    jj[l] = rec[l].j;
    damping[l] = rec[l].damping;
    xi[l] = rec[l].xi;
    if constexpr (Law::tangential::keeps_velocity) {
      vt_previous[l] = rec[l].vt_previous;
      touched[l] = double(rec[l].touching);  // 0 or 1; a conversion, not a branch
    }
  }
  const V r_i = gather<V>(a.radius, ii), r_j = gather<V>(a.radius, jj);
  const NormalPart<V> h = contact_law_normal<V, Law>(
      law, load<V>(b.nx + k), load<V>(b.ny + k), load<V>(b.delta + k), r_i, r_j,
      gather<V>(a.vx, jj) - gather<V>(a.vx, ii), gather<V>(a.vy, jj) - gather<V>(a.vy, ii),
      gather<V>(a.w, ii), gather<V>(a.w, jj), load<V>(damping), load<V>(xi),
      load<V>(vt_previous), load<V>(touched), dt_inc);
  store<V>(b.t_i + k, h.a_i);  // slots reused, see BlockArrays
  store<V>(b.t_j + k, h.a_j);
  store<V>(b.fx + k, h.fn);
  store<V>(b.fy + k, h.fn_elastic);
  store<V>(b.xi + k, h.xi);
  if constexpr (Law::tangential::keeps_velocity) store<V>(b.vt + k, h.vt);
  if constexpr (!Law::tangential_law::constant) store<V>(b.kt + k, h.k_t);
}

// Pass 2b for the kLanes<V> pairs at k of the block's arrays.
template <class V, class Law>
inline void law_tangential_on_pairs(const LawConstants& law, BlockArrays& b, std::size_t k) {
  V k_t;
  if constexpr (Law::tangential_law::constant) k_t = splat<V>(law.k_t);
  else k_t = load<V>(b.kt + k);
  const NormalPart<V> h{load<V>(b.t_i + k), load<V>(b.t_j + k), load<V>(b.fx + k),
                        load<V>(b.fy + k), load<V>(b.xi + k), V{}, k_t};  // v_t: pass 3 reads b.vt
  const LawResult<V> f = contact_law_tangential<V, Law>(law, load<V>(b.nx + k), load<V>(b.ny + k), h);
  store<V>(b.fx + k, f.fx);
  store<V>(b.fy + k, f.fy);
  store<V>(b.t_i + k, f.torque_i);
  store<V>(b.t_j + k, f.torque_j);
  store<V>(b.xi + k, f.xi);
  store_flags(b.slip + k, f.slip);
}

template <class Law>
void accumulate(const ContactCoefficients& p, std::vector<ContactRecord>& pairs, const ContactArrays& a,
                double dt_inc, ContactEvents& ev) {
  const LawConstants law = law_constants(p);
  std::size_t touching = 0, sliding = 0;
  // Pairs come sorted by i: the force on the current i is summed in registers and written
  // once per i, which keeps consecutive pairs independent (no store-to-load chain).
  constexpr std::uint32_t none = ~std::uint32_t(0);
  std::uint32_t cur = none;
  double fxi = 0.0, fyi = 0.0, tqi = 0.0;
  double* const fx = a.fx;
  double* const fy = a.fy;
  double* const tq = a.torque;
  auto flush = [&] {
    if (cur == none) return;
    fx[cur] += fxi;
    fy[cur] += fyi;
    tq[cur] += tqi;
  };
  thread_local BlockArrays b;
  const std::size_t np = pairs.size();
  for (std::size_t base = 0; base < np; base += kBlock) {
    const std::size_t m = std::min(kBlock, np - base);
    const std::size_t even = m & ~std::size_t(1);
    ContactRecord* const block = pairs.data() + base;
    // 1. the pair kinematics
    for (std::size_t k = 0; k < even; k += 2) kinematics<Pack>(a, block + k, b, k);
    if (even < m) kinematics<double>(a, block + even, b, even);
    // 2a, 2b. the law, in two halves
    for (std::size_t k = 0; k < even; k += 2)
      law_normal_on_pairs<Pack, Law>(law, a, block + k, b, k, dt_inc);
    if (even < m)
      law_normal_on_pairs<double, Law>(law, a, block + even, b, even, dt_inc);
    for (std::size_t k = 0; k < even; k += 2) law_tangential_on_pairs<Pack, Law>(law, b, k);
    if (even < m) law_tangential_on_pairs<double, Law>(law, b, even);
    // 3. contacts, springs and sums, in (i, j) order
    for (std::size_t k = 0; k < m; ++k) {
      ContactRecord& c = block[k];
      if (b.apart[k]) {
        // Apart: a contact that just opened forgets its history.
        if (c.touching) {
          ++ev.broken;
          c.touching = 0;
          c.sliding = 0;
          c.xi = 0.0;
          if constexpr (Law::tangential::keeps_velocity) c.vt_previous = 0.0;
        }
        continue;
      }
      if (!c.touching) {
        ++ev.made;
        c.touching = 1;
      }
      if (!(b.d[k] > 0.0))
        throw Error::internal("blow-up: non-finite or coincident disc centres",
                              {"", "contact", std::to_string(c.i) + "," + std::to_string(c.j), ""});
      c.xi = b.xi[k];
      c.sliding = b.slip[k];
      if constexpr (Law::tangential::keeps_velocity) c.vt_previous = b.vt[k];
      const std::uint32_t i = c.i, j = c.j;
      if (i != cur) {
        flush();
        cur = i;
        fxi = fyi = tqi = 0.0;
      }
      fxi -= b.fx[k];
      fyi -= b.fy[k];
      tqi += b.t_i[k];
      fx[j] += b.fx[k];
      fy[j] += b.fy[k];
      tq[j] += b.t_j[k];
      ++touching;
      sliding += c.sliding;
    }
  }
  flush();
  ev.touching = touching;
  ev.sliding = sliding;
}

}  // namespace

}  // namespace gsr::dem
