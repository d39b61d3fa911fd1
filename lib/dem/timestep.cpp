#include "dem/timestep.hpp"

#include <algorithm>
#include <complex>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <tuple>

#include "core/error.hpp"

namespace gsr::dem {

double undamped_contact_time(double k_n, double m_eff) { return pi * std::sqrt(m_eff / k_n); }

double damped_contact_time(double k_n, double m_eff, double zeta) {
  if (zeta >= 1.0) return std::numeric_limits<double>::infinity();
  return pi / (std::sqrt(k_n / m_eff) * std::sqrt(1.0 - zeta * zeta));
}

namespace {

// The two smallest and the largest mobile masses; whether any disc is fixed.
struct MassRange {
  double m1 = 0, m2 = 0, big1 = 0, big2 = 0;
  std::size_t mobile = 0;
  bool any_fixed = false;
};

MassRange mass_range(const ParticleState& s) {
  MassRange r;
  const double inf = std::numeric_limits<double>::infinity();
  r.m1 = r.m2 = inf;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.fixed[i]) {
      r.any_fixed = true;
      continue;
    }
    ++r.mobile;
    const double m = s.mass[i];
    if (m < r.m1) {
      r.m2 = r.m1;
      r.m1 = m;
    } else if (m < r.m2) {
      r.m2 = m;
    }
    if (m > r.big1) {
      r.big2 = r.big1;
      r.big1 = m;
    } else if (m > r.big2) {
      r.big2 = m;
    }
  }
  return r;
}

}  // namespace

double smallest_pair_mass(const ParticleState& s) {
  const MassRange r = mass_range(s);
  double best = std::numeric_limits<double>::infinity();
  if (r.mobile >= 2) best = r.m1 * r.m2 / (r.m1 + r.m2);
  if (r.mobile >= 1 && r.any_fixed) best = std::min(best, r.m1);
  return best;
}

double largest_pair_mass(const ParticleState& s) {
  const MassRange r = mass_range(s);
  double best = 0.0;
  if (r.mobile >= 2) best = r.big1 * r.big2 / (r.big1 + r.big2);
  if (r.mobile >= 1 && r.any_fixed) best = std::max(best, r.big1);
  return best;
}

Eigen::Matrix4d amplification_matrix(Scheme scheme, VerletVelocity vv, double omega_h,
                                     double zeta) {
  // One disc, unit mass, h = 1, w = omega_h: x'' = -w^2 x - 2 zeta w x'.
  const Integrator integ(scheme, vv, 1.0);
  const std::uint8_t mobile = 0;
  const double inv_m = 1.0;
  const int dim = scheme == Scheme::gear4 ? 4 : 3;
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  for (int col = 0; col < dim; ++col) {
    double q[4] = {0, 0, 0, 0};
    q[col] = 1.0;
    Coordinate c{&q[0], &q[1], &q[2], &q[3]};
    double v = 0.0;
    integ.predict(c, &v, &mobile, 1);
    const double force = -omega_h * omega_h * q[0] - 2.0 * zeta * omega_h * v;
    const double mobile_factor = 1.0;
    integ.correct(c, &force, &inv_m, 0.0, &mobile_factor, 1);
    for (int row = 0; row < dim; ++row) a(row, col) = q[row];
  }
  return a;
}

double spectral_radius(const Eigen::Matrix4d& a) {
  // Characteristic polynomial by Faddeev-LeVerrier, roots by Durand-Kerner: enough for a
  // 4x4 (and free of the warnings Eigen's EigenSolver raises under -Wall).
  double c[5];  // p(z) = sum c[k] z^k, c[4] = 1
  c[4] = 1.0;
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  for (int k = 1; k <= 4; ++k) {
    m = a * m + c[5 - k] * Eigen::Matrix4d::Identity();
    c[4 - k] = -(a * m).trace() / double(k);
  }
  using cd = std::complex<double>;
  auto p = [&](cd z) { return (((z + c[3]) * z + c[2]) * z + c[1]) * z + c[0]; };
  cd z[4];
  const cd seed(0.4, 0.9);
  z[0] = cd(1.0, 0.0);
  for (int k = 1; k < 4; ++k) z[k] = z[k - 1] * seed;
  for (int it = 0; it < 2000; ++it) {
    double change = 0.0;
    for (int k = 0; k < 4; ++k) {
      cd den(1.0, 0.0);
      for (int j = 0; j < 4; ++j)
        if (j != k) den *= z[k] - z[j];
      if (std::abs(den) == 0.0) den = cd(1e-300, 0.0);
      const cd step = p(z[k]) / den;
      z[k] -= step;
      change = std::max(change, std::abs(step));
    }
    if (change < 1e-15) break;
  }
  double rho = 0.0;
  for (const cd& r : z) rho = std::max(rho, std::abs(r));
  return rho;
}

namespace {

double compute_stability_limit(Scheme scheme, VerletVelocity vv, double zeta) {
  // Scan upward in steps of 0.01 until the first unstable point, then bisect.
  const double tol = 1e-12;
  auto stable = [&](double wh) {
    return spectral_radius(amplification_matrix(scheme, vv, wh, zeta)) <= 1.0 + tol;
  };
  double lo = 0.0, hi = 0.0;
  const double step = 0.01;
  for (int k = 1;; ++k) {
    hi = step * k;
    if (!stable(hi)) break;
    lo = hi;
    if (k > 100000) return hi;  // stable everywhere we looked
  }
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

double stability_limit(Scheme scheme, VerletVelocity vv, double zeta) {
  // A pure function of its arguments, and some hundred 4x4 spectral radii: every engine
  // built checks its time step (a grain-by-grain deposition builds one per grain), so each
  // limit is computed once per process.
  if (std::isnan(zeta)) return compute_stability_limit(scheme, vv, zeta);  // no order for NaN keys
  static std::mutex lock;
  static std::map<std::tuple<Scheme, VerletVelocity, double>, double> known;
  const auto key = std::make_tuple(scheme, vv, zeta);
  {
    std::lock_guard<std::mutex> g(lock);
    if (const auto it = known.find(key); it != known.end()) return it->second;
  }
  const double limit = compute_stability_limit(scheme, vv, zeta);
  std::lock_guard<std::mutex> g(lock);
  known.emplace(key, limit);
  return limit;
}

StabilityMargin stability_margin(const ContactCoefficients& p, Scheme scheme, VerletVelocity vv,
                                 double m_min, double m_max, double dt) {
  // Normal modes: the damping ratio depends on m_eff only for lammps_single, so sample
  // the range of pair masses there; otherwise the lightest pair binds.
  StabilityMargin worst;
  double worst_ratio = -1.0;
  auto consider = [&](double omega, double zeta, double m, bool tangential) {
    StabilityMargin s;
    s.omega_h = omega * dt;
    s.zeta = zeta;
    s.contact_limit = stability_limit(scheme, vv, zeta);
    s.limit = kPackingStabilityFactor * s.contact_limit;
    s.m_eff = m;
    s.tangential = tangential;
    s.dt_max = s.limit / omega;
    const double ratio = s.omega_h / s.limit;
    if (ratio > worst_ratio) {
      worst_ratio = ratio;
      worst = s;
    }
  };
  const int samples = (p.damping == DampingModel::lammps_single && m_max > m_min) ? 9 : 1;
  for (int k = 0; k < samples; ++k) {
    // Geometric sampling of [m_min, m_max] without pow: m_min * (m_max/m_min)^(k/(S-1)).
    double m = m_min;
    if (samples > 1) {
      const double r = std::sqrt(std::sqrt(std::sqrt(m_max / m_min)));  // (ratio)^(1/8)
      for (int e = 0; e < k; ++e) m *= r;
    }
    consider(std::sqrt(p.k_n / m), damping_ratio(p, m), m, false);
  }
  // Tangential-rotational mode of a sticking contact: the relative tangential
  // displacement has inverse mass 1/m_i + 1/m_j + a_i^2/I_i + a_j^2/I_j = 3/m_eff for
  // discs; undamped.
  if (p.k_t > 0.0) consider(std::sqrt(3.0 * p.k_t / m_min), 0.0, m_min, true);
  return worst;
}

void check_time_step(const ContactCoefficients& p, Scheme scheme, VerletVelocity vv, double m_min,
                     double m_max, double dt) {
  const StabilityMargin s = stability_margin(p, scheme, vv, m_min, m_max, dt);
  if (s.omega_h > s.limit) {
    std::ostringstream msg, got, want;
    msg.precision(6);
    got.precision(6);
    want.precision(6);
    msg << "time step above the stability limit of "
        << (scheme == Scheme::gear4 ? "the Gear scheme" : "velocity Verlet") << " for the "
        << (s.tangential ? "tangential" : "normal") << " mode of the stiffest contact (m_eff = "
        << s.m_eff << ", damping ratio " << s.zeta << "): omega*dt = " << s.omega_h
        << " > limit " << s.limit << " (" << kPackingStabilityFactor << " x the single-contact limit "
        << s.contact_limit << ": packings go unstable below it, docs/stability.md)";
    got << dt;
    want << "dt <= " << s.dt_max;
    throw Error::input(msg.str(), {"", "dt", got.str(), want.str()});
  }
}

}  // namespace gsr::dem
