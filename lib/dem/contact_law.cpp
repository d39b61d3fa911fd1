// The contact law of the engine (Atman et al. 2005, "Simulation model and parameters").
//
// Two discs i < j with centres x_i, x_j, radii R_i, R_j touch when the overlap
//   delta = R_i + R_j - |x_j - x_i|  >=  0.
// n = (x_j - x_i)/|x_j - x_i| points from i to j, t = (-n_y, n_x). All forces below are
// the force on j; i receives the opposite force (Newton's third law, exactly).
//
// Normal force (Kelvin-Voigt):  f_n = k_n delta - c v_n,  v_n = (v_rel . n) > 0 opening.
//   c = 2 zeta sqrt(k_n m_eff) by default (every pair has damping ratio zeta; zeta = 1 is
//   the paper's "critical damping"), or c = m_eff gamma_n (LAMMPS, one rate for all pairs).
//   m_eff = m_i m_j / (m_i + m_j); with a fixed grain m_eff = mass of the mobile grain.
//   Clipping (default on): the TOTAL normal force is clipped at 0, so a contact never
//   attracts; the dashpot may still reduce the repulsion. A consequence: an unloading
//   contact stops pushing when k_n delta = c v_n, before delta returns to 0, and the
//   discs then separate freely. With clipping off (LAMMPS deck) the linear
//   spring-dashpot acts until delta = 0 and may pull at the end of a collision.
//
// Tangential force: an incremental spring f_t = -k_t s, where s is the stored relative
//   tangential displacement of the contact points. Each evaluation
//     1. rotates s into the current tangent line: its normal component is removed and its
//        length restored (the contact pair rotated rigidly, the spring goes with it).
//        In 2D, with s = xi t, this keeps the signed length xi and takes the new t (the
//        rotation in one step is far below 90 degrees): the record stores xi only, and
//        the rotation costs nothing;
//     2. adds v_t dt, v_t = tangential relative velocity of the contact points, including
//        the rotations: v_rel = v_j - v_i - (a_i w_i + a_j w_j) t with lever arms a;
//     3. applies Coulomb: if |k_t s| > mu f_n the contact slides, the force is mu f_n along
//        -s and the spring is truncated to |s| = mu f_n / k_t (sliding flag set).
//   f_n in the cap is the total normal force (default, as LAMMPS) or k_n delta.
//   No tangential dashpot. Static and dynamic friction coefficients are the same (mu).
//
// Torques: the contact force acts at the contact point, a_i n from centre i and -a_j n
//   from centre j; a = R - delta/2 (default: the arms sum to |x_j - x_i|, so each contact
//   conserves angular momentum to round-off) or a = R (LAMMPS).
//
// The spring integration is the rectangle rule at the velocity of the force evaluation
// (the predicted one for Gear, see integrator.cpp): s(t+h) = s(t) + h v_t(t+h).
#include "dem/contact_law.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace gsr::dem {

namespace {

// The law for one touching pair; inlined into the loop below. The three switches of
// ContactParams are template arguments so the hot loop carries no test for them.
template <bool kMidpointLever, bool kClip, bool kCapOnTotal>
inline ContactForce contact_law(const ContactParams& p, double nx, double ny, double delta,
                                double r_i, double r_j, double dvx, double dvy, double w_i,
                                double w_j, double dt_inc, ContactRecord& c) {
  ContactForce f;

  // Lever arms from each centre to the contact point.
  const double a_i = kMidpointLever ? r_i - 0.5 * delta : r_i;
  const double a_j = kMidpointLever ? r_j - 0.5 * delta : r_j;

  // Relative velocity of the contact points (j's point relative to i's point).
  const double tx = -ny, ty = nx;
  const double spin = a_i * w_i + a_j * w_j;
  const double vrx = dvx - spin * tx;
  const double vry = dvy - spin * ty;

  // Normal force: linear spring plus viscous dashpot, optionally no attraction.
  const double vn = vrx * nx + vry * ny;
  const double fn_elastic = p.k_n * delta;
  double fn = fn_elastic - c.damping * vn;
  if (kClip && fn < 0.0) fn = 0.0;

  // The stored spring follows the tangent line of the rotated pair (xi along the new t,
  // length kept), then advances by the tangential relative displacement of this step.
  const double vt = vrx * tx + vry * ty;
  c.xi += vt * dt_inc;

  // Trial elastic tangential force, then the Coulomb cap (slip truncates the spring).
  double ft = -p.k_t * c.xi;
  const double fn_cap = kCapOnTotal ? std::fabs(fn) : fn_elastic;
  const double ft_max = p.mu * fn_cap;
  // (Written as selects rather than a branch: slip is frequent and unpredictable.)
  const bool slip = std::fabs(ft) > ft_max;
  const double ft_capped = std::min(std::max(ft, -ft_max), ft_max);
  c.xi = slip ? -ft_capped / p.k_t : c.xi;  // on slip |xi| = mu f_n / k_t
  ft = ft_capped;
  c.sliding = slip ? 1 : 0;

  // Total force on j and the torques on both discs (the normal part has no torque).
  f.fx = fn * nx + ft * tx;
  f.fy = fn * ny + ft * ty;
  f.torque_i = -a_i * ft;  // (a_i n) x (-ft t)
  f.torque_j = -a_j * ft;  // (-a_j n) x (+ft t)
  f.f_n = fn;
  f.f_t = ft;
  return f;
}

}  // namespace

void ContactParams::validate() const {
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
}

ContactParams ContactParams::lammps_hooke_history(double k_n, double k_t, double mu,
                                                  double m_eff_min) {
  ContactParams p;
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

double damping_coefficient(const ContactParams& p, double m_eff) {
  if (p.damping == DampingModel::lammps_single) return m_eff * p.gamma_n;
  return 2.0 * p.zeta * std::sqrt(p.k_n * m_eff);
}

double damping_ratio(const ContactParams& p, double m_eff) {
  return damping_coefficient(p, m_eff) / (2.0 * std::sqrt(p.k_n * m_eff));
}

namespace {

// Calls f.template operator()<kMid, kClip, kCapOnTotal>() for the switches of p.
template <class F>
decltype(auto) with_law_switches(const ContactParams& p, F&& f) {
  const bool mid = p.lever == LeverArm::overlap_midpoint;
  const bool total = p.coulomb == CoulombNormal::total;
  if (mid && p.clip_normal && total) return f.template operator()<true, true, true>();
  if (mid && p.clip_normal) return f.template operator()<true, true, false>();
  if (mid && total) return f.template operator()<true, false, true>();
  if (mid) return f.template operator()<true, false, false>();
  if (p.clip_normal && total) return f.template operator()<false, true, true>();
  if (p.clip_normal) return f.template operator()<false, true, false>();
  if (total) return f.template operator()<false, false, true>();
  return f.template operator()<false, false, false>();
}

template <bool kMid, bool kClip, bool kCapOnTotal>
void accumulate(const ContactParams& p, std::vector<ContactRecord>& pairs, const ContactArrays& a,
                double dt_inc, ContactEvents& ev);

}  // namespace

ContactForce evaluate_contact(const ContactParams& p, double nx, double ny, double delta,
                              double r_i, double r_j, double dvx, double dvy, double w_i,
                              double w_j, double dt_inc, ContactRecord& rec) {
  return with_law_switches(p, [&]<bool kMid, bool kClip, bool kCap>() {
    return contact_law<kMid, kClip, kCap>(p, nx, ny, delta, r_i, r_j, dvx, dvy, w_i, w_j, dt_inc, rec);
  });
}

void accumulate_contact_forces(const ContactParams& p, std::vector<ContactRecord>& pairs,
                               const ContactArrays& a, double dt_inc, ContactEvents& ev) {
  with_law_switches(p, [&]<bool kMid, bool kClip, bool kCap>() {
    accumulate<kMid, kClip, kCap>(p, pairs, a, dt_inc, ev);
  });
}

namespace {

template <bool kMid, bool kClip, bool kCapOnTotal>
void accumulate(const ContactParams& p, std::vector<ContactRecord>& pairs, const ContactArrays& a,
                double dt_inc, ContactEvents& ev) {
  std::size_t touching = 0, sliding = 0;
  // Pairs come sorted by i: the force on the current i is summed in registers and written
  // once per i, which keeps consecutive pairs independent (no store-to-load chain).
  constexpr std::uint32_t none = ~std::uint32_t(0);
  std::uint32_t cur = none;
  double fxi = 0.0, fyi = 0.0, tqi = 0.0;
  auto flush = [&] {
    if (cur == none) return;
    a.fx[cur] += fxi;
    a.fy[cur] += fyi;
    a.torque[cur] += tqi;
  };
  // Pass 1: the separation of every candidate pair, then its length and inverse in a
  // loop of their own. sqrt and the division are the longest-latency operations of the
  // law; done apart (two at a time by the compiler's packed sqrt/div, which round exactly
  // as the scalar ones) they no longer stall the contact loop after each mispredicted
  // touching test (dense packing: 10 % faster). Same operations in the same order: the
  // same bits. (Listing only the touching pairs for the law was slower: measured.)
  const std::size_t np = pairs.size();
  thread_local std::vector<double> geometry;  // per pair: dx, dy, d^2, d, 1/d
  geometry.resize(5 * np);
  double* const gdx = geometry.data();
  double* const gdy = gdx + np;
  double* const gd2 = gdy + np;
  double* const gd = gd2 + np;
  double* const ginv = gd + np;
  for (std::size_t k = 0; k < np; ++k) {
    const std::uint32_t i = pairs[k].i, j = pairs[k].j;
    const double dx = a.x[j] - a.x[i] + pairs[k].shift;
    const double dy = a.y[j] - a.y[i];
    gdx[k] = dx;
    gdy[k] = dy;
    gd2[k] = dx * dx + dy * dy;
  }
  for (std::size_t k = 0; k < np; ++k) {
    gd[k] = std::sqrt(gd2[k]);
    ginv[k] = 1.0 / gd[k];
  }
  // Pass 2: the law, pair by pair in (i, j) order.
  for (std::size_t k = 0; k < np; ++k) {
    ContactRecord& c = pairs[k];
    const std::uint32_t i = c.i, j = c.j;
    const double dx = gdx[k], dy = gdy[k];
    const double rsum = a.radius[i] + a.radius[j];
    if (gd2[k] > rsum * rsum) {
      // Apart: a contact that just opened forgets its history.
      if (c.touching) {
        ++ev.broken;
        c.touching = 0;
        c.sliding = 0;
        c.xi = 0.0;
      }
      continue;
    }
    if (!c.touching) {
      ++ev.made;
      c.touching = 1;
    }
    const double d = gd[k];
    if (!(d > 0.0))
      throw Error::internal("blow-up: non-finite or coincident disc centres",
                            {"", "contact", std::to_string(i) + "," + std::to_string(j), ""});
    const double inv_d = ginv[k];
    const double nx = dx * inv_d, ny = dy * inv_d;
    const ContactForce f =
        contact_law<kMid, kClip, kCapOnTotal>(p, nx, ny, rsum - d, a.radius[i], a.radius[j], a.vx[j] - a.vx[i],
                    a.vy[j] - a.vy[i], a.w[i], a.w[j], dt_inc, c);
    if (i != cur) {
      flush();
      cur = i;
      fxi = fyi = tqi = 0.0;
    }
    fxi -= f.fx;
    fyi -= f.fy;
    tqi += f.torque_i;
    a.fx[j] += f.fx;
    a.fy[j] += f.fy;
    a.torque[j] += f.torque_j;
    ++touching;
    sliding += c.sliding;
  }
  flush();
  ev.touching = touching;
  ev.sliding = sliding;
}

}  // namespace

}  // namespace gsr::dem
