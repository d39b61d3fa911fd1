#include "response/static_network.hpp"

#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>

#include "core/eigen_blocking.hpp"
#include "core/error.hpp"
#include "dem/contact_law_parts.hpp"

namespace gsr::response {

namespace {

// Geometry and static forces of one contact at a state (contact_law.cpp at rest; the lever
// arm and the force assembly are dem/contact_law_parts.hpp).
struct ContactGeometry {
  double nx, ny, tx, ty;  // unit normal (i -> j) and tangent t = (-n_y, n_x)
  double length, overlap;
  double a_i, a_j;        // lever arms (R - delta/2, or R)
  double arm_slope;       // d a / d delta of both arms (-1/2, or 0)
  double k_t, k_t_slope;  // the tangential spring's stiffness k_t(delta) and its d / d delta
  double f_n, f_t;        // f(delta) (no clipping: the network is fixed) and the spring force
  bool capped;            // |k_t xi| > mu f_n: the contact slides, f_t = slip mu f_n
  double slip;            // sign of f_t when capped
};

ContactGeometry geometry(const StaticNetwork::Contact& c, const StaticState& s, std::size_t k,
                         const std::vector<double>& radius, const dem::ContactCoefficients& p) {
  ContactGeometry g;
  const double r_i = radius[c.i], r_j = radius[c.j];
  const dem::PairGeometry<double> pg = dem::pair_geometry(s.x[c.j] - s.x[c.i] + c.shift, s.y[c.j] - s.y[c.i] + c.shift_y, r_i, r_j);
  g.length = pg.distance;
  g.nx = pg.nx;
  g.ny = pg.ny;
  g.tx = -g.ny;
  g.ty = g.nx;
  g.overlap = pg.delta;
  const bool midpoint = p.lever == dem::LeverArm::overlap_midpoint;
  g.a_i = dem::lever_arm(midpoint, r_i, g.overlap);
  g.a_j = dem::lever_arm(midpoint, r_j, g.overlap);
  g.arm_slope = dem::lever_arm_slope(midpoint);
  g.f_n = dem::elastic_normal_force(p, g.overlap, r_i, r_j);
  g.k_t = dem::tangential_stiffness(p, g.overlap, r_i, r_j);
  g.k_t_slope = dem::tangential_stiffness_slope(p, g.overlap, r_i, r_j);
  // Coulomb, as the engine: a spring beyond the cap slides at the cap. During a polish the
  // regime of each contact is frozen (s.slip: 0 stick, +-1 sliding with that sign of f_t).
  const double cap = p.mu * std::max(g.f_n, 0.0);
  if (s.slip.empty()) {
    const dem::CappedSpring<double> spring = dem::coulomb_spring(g.k_t, s.xi[k], cap);
    g.capped = spring.slip;
    g.f_t = spring.f_t;
    g.slip = -g.k_t * s.xi[k] < 0.0 ? -1.0 : 1.0;  // the spring's sign, also for a cap of 0
  } else {
    g.capped = s.slip[k] != 0;
    g.slip = s.slip[k];
    g.f_t = g.capped ? g.slip * cap : -g.k_t * s.xi[k];
  }
  return g;
}

using Matrix = Eigen::SparseMatrix<double>;

}  // namespace

StaticNetwork::StaticNetwork(const dem::EngineSnapshot& snapshot, const dem::EngineParams& params)
    : StaticNetwork(snapshot, params, {}) {}

StaticNetwork::StaticNetwork(const dem::EngineSnapshot& snapshot, const dem::EngineParams& params,
                             const std::vector<double>& shift_y)
    : params_(params), base_(snapshot), pair_shift_y_(shift_y) {
  if (!shift_y.empty() && shift_y.size() != snapshot.pairs.size())
    throw Error::internal("a y shift for every pair of the snapshot, or none");
  pin_eigen_blocking();  // before SparseLU's first dense product (core/eigen_blocking.hpp)
  const std::size_t n = snapshot.radius.size();
  dof_of_.assign(n, -1);
  mass_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    mass_[i] = params.density * dem::pi * snapshot.radius[i] * snapshot.radius[i];
    if (!snapshot.fixed[i]) {
      dof_of_[i] = static_cast<std::int64_t>(3 * mobile_.size());
      mobile_.push_back(static_cast<std::uint32_t>(i));
    }
  }
  for (std::size_t k = 0; k < snapshot.pairs.size(); ++k) {
    const dem::ContactRecord& r = snapshot.pairs[k];
    if (r.touching && !(snapshot.fixed[r.i] && snapshot.fixed[r.j]))
      contacts_.push_back({r.i, r.j, r.shift, shift_y.empty() ? 0.0 : shift_y[k], k});
  }
}

StaticState StaticNetwork::state() const {
  StaticState s{base_.x[0], base_.y[0], base_.theta[0], {}};
  s.xi.reserve(contacts_.size());
  for (const Contact& c : contacts_) s.xi.push_back(base_.pairs[c.pair_index].xi);
  return s;
}

StaticForces StaticNetwork::forces(const StaticState& s, const std::vector<double>& ext_fx,
                                   const std::vector<double>& ext_fy) const {
  const std::size_t n = base_.radius.size();
  StaticForces f;
  f.fx = ext_fx;
  f.fy = ext_fy;
  f.torque.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    if (!base_.fixed[i]) f.fy[i] -= mass_[i] * params_.gravity;
  f.f_n.resize(contacts_.size());
  f.f_t.resize(contacts_.size());
  f.overlap.resize(contacts_.size());
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    const Contact& c = contacts_[k];
    const ContactGeometry g = geometry(c, s, k, base_.radius, params_.contact);
    dem::add_pair_force(dem::contact_force(g.f_n, g.f_t, g.nx, g.ny, g.a_i, g.a_j), c.i, c.j, f.fx, f.fy,
                        f.torque);
    f.f_n[k] = g.f_n;
    f.f_t[k] = g.f_t;
    f.overlap[k] = g.overlap;
  }
  return f;
}

// Solves J d = rhs for the mobile DOFs, J = dG/du the Jacobian of the residual G (the
// forces above on mobile discs) with the springs following incrementally. Per sticking
// contact, with r = u_j - u_i, k = df_n/d delta the normal law's stiffness (k_n for the
// linear spring), s = da/d delta the lever arm's slope (-1/2 for the midpoint arm, 0 for
// the radius), k_t = k_t(delta) the tangential law's stiffness and k_t' its slope
// (docs/response.md; sliding contacts: f_t = slip mu f_n), g = d f_t / d r =
// -k_t t + k_t' xi n:
//   dF_j/dr      = -k n n^T + t g^T + (f_n/L) t t^T - (f_t/L) n t^T
//   dF_j/dth_i,j = k_t a_{i,j} t
//   dtau_i/dr    = s f_t n^T - a_i g^T          dtau_i/dth_i = -k_t a_i^2, dtau_i/dth_j = -k_t a_i a_j
//   dtau_j/dr    = s f_t n^T - a_j g^T          dtau_j/dth_j = -k_t a_j^2, dtau_j/dth_i = -k_t a_i a_j
// and F_i = -F_j.
std::shared_ptr<const StaticNetwork::Factorization> StaticNetwork::factor(const StaticState& s) const {
  const auto ndof = static_cast<Eigen::Index>(mobile_dofs());
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(contacts_.size() * 36);
  const double kn = params_.contact.k_n;
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    const Contact& c = contacts_[k];
    const ContactGeometry g = geometry(c, s, k, base_.radius, params_.contact);
    const double n[2] = {g.nx, g.ny}, t[2] = {g.tx, g.ty};
    const double arm[2] = {g.a_i, g.a_j};
    // Derivatives of f_t: sticking f_t = -k_t(delta) xi (dxi = dr.t - a_i dth_i - a_j dth_j,
    // d delta = -n.dr); sliding f_t = slip mu f_n, independent of the rotations.
    const double k_law = dem::normal_stiffness(params_.contact, g.overlap, base_.radius[c.i], base_.radius[c.j]);
    double gr[2], gth[2];
    for (int b = 0; b < 2; ++b) {
      gr[b] = g.capped ? -g.slip * params_.contact.mu * k_law * n[b] : -g.k_t * t[b];
      if (!g.capped && g.k_t_slope != 0.0) gr[b] += g.k_t_slope * s.xi[k] * n[b];
      gth[b] = g.capped ? 0.0 : g.k_t * arm[b];
    }
    double A[2][2];
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        A[a][b] = -k_law * n[a] * n[b] + t[a] * gr[b] + (g.f_n / g.length) * t[a] * t[b] -
                  (g.f_t / g.length) * n[a] * t[b];
    // Rows: G of disc (0: i, 1: j), columns: u of disc (0: i, 1: j). dG/du as 3x3 blocks.
    const std::uint32_t disc[2] = {c.i, c.j};
    for (int row = 0; row < 2; ++row) {
      const std::int64_t r0 = dof_of_[disc[row]];
      if (r0 < 0) continue;
      const double force_sign = row == 1 ? 1.0 : -1.0;  // F_j = +F, F_i = -F
      for (int col = 0; col < 2; ++col) {
        const std::int64_t c0 = dof_of_[disc[col]];
        if (c0 < 0) continue;
        const double r_sign = col == 1 ? 1.0 : -1.0;  // dr/du_j = +1, dr/du_i = -1
        auto add = [&](int a, int b, double v) {
          if (v != 0.0) triplets.emplace_back(r0 + a, c0 + b, v);
        };
        for (int a = 0; a < 2; ++a) {
          for (int b = 0; b < 2; ++b) add(a, b, force_sign * r_sign * A[a][b]);
          add(a, 2, force_sign * gth[col] * t[a]);
        }
        for (int b = 0; b < 2; ++b)
          add(2, b, r_sign * (g.arm_slope * g.f_t * n[b] - arm[row] * gr[b]));
        add(2, 2, -arm[row] * gth[col]);
      }
    }
  }
  // A disc whose contacts all slide has no rotational stiffness (a free spin of the static
  // problem): a stiffness 1e-10 k_n on every diagonal keeps J invertible. It changes only
  // the Newton step, not the equations whose residual decides convergence.
  for (std::uint32_t i : mobile_) {
    const auto d = dof_of_[i];
    const double r = base_.radius[i];
    triplets.emplace_back(d, d, -1e-10 * kn);
    triplets.emplace_back(d + 1, d + 1, -1e-10 * kn);
    triplets.emplace_back(d + 2, d + 2, -1e-10 * kn * r * r);
  }
  Matrix J(ndof, ndof);
  J.setFromTriplets(triplets.begin(), triplets.end());
  J.makeCompressed();
  auto f = std::make_shared<Factorization>();
  f->lu = std::make_unique<SparseLu>(ndof, J.outerIndexPtr(), J.innerIndexPtr(), J.valuePtr());
  return f;
}

void StaticNetwork::solve(const Factorization& f, std::vector<double>& rhs) const {
  std::lock_guard<std::mutex> guard(f.lock);  // one solve at a time on a shared factorization
  f.lu->solve(rhs);
}

void StaticNetwork::factorize(const StaticState& s) { reference_lu_ = factor(s); }

std::vector<std::int8_t> StaticNetwork::regimes(const StaticState& s) const {
  StaticState natural = s;
  natural.slip.clear();
  std::vector<std::int8_t> r(contacts_.size(), 0);
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    const ContactGeometry g = geometry(contacts_[k], natural, k, base_.radius, params_.contact);
    if (g.capped) r[k] = static_cast<std::int8_t>(g.slip);
  }
  return r;
}



void StaticNetwork::displace(StaticState& s, const std::vector<double>& ux, const std::vector<double>& uy,
                             const std::vector<double>& utheta) const {
  // Springs first, with the geometry before the move (the engine's rectangle rule).
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    const Contact& c = contacts_[k];
    const ContactGeometry g = geometry(c, s, k, base_.radius, params_.contact);
    const double drx = ux[c.j] - ux[c.i], dry = uy[c.j] - uy[c.i];
    s.xi[k] += drx * g.tx + dry * g.ty - g.a_i * utheta[c.i] - g.a_j * utheta[c.j];
  }
  for (std::uint32_t i : mobile_) {
    s.x[i] += ux[i];
    s.y[i] += uy[i];
    s.theta[i] += utheta[i];
  }
  // A spring beyond the cap at the new geometry slides: truncated to the cap (the engine).
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    const ContactGeometry g = geometry(contacts_[k], s, k, base_.radius, params_.contact);
    if (g.capped) s.xi[k] = -g.f_t / g.k_t;
  }
}

void StaticNetwork::linear_response(const StaticState& s, const std::vector<double>& fx,
                                    const std::vector<double>& fy, std::vector<double>& ux,
                                    std::vector<double>& uy, std::vector<double>& utheta) const {
  // K u = f with K = -J.
  std::vector<double> rhs(mobile_dofs());
  for (std::uint32_t i : mobile_) {
    const auto d = static_cast<std::size_t>(dof_of_[i]);
    rhs[d] = -fx[i];
    rhs[d + 1] = -fy[i];
    rhs[d + 2] = 0.0;
  }
  solve(reference_lu_ ? *reference_lu_ : *factor(s), rhs);
  const std::size_t n = base_.radius.size();
  ux.assign(n, 0.0);
  uy.assign(n, 0.0);
  utheta.assign(n, 0.0);
  for (std::uint32_t i : mobile_) {
    const auto d = static_cast<std::size_t>(dof_of_[i]);
    ux[i] = rhs[d];
    uy[i] = rhs[d + 1];
    utheta[i] = rhs[d + 2];
  }
}

PolishResult StaticNetwork::polish(StaticState& s, const std::vector<double>& ext_fx,
                                   const std::vector<double>& ext_fy, double tolerance,
                                   int max_iterations, bool reuse,
                                   const std::vector<std::int8_t>* frozen) const {
  PolishResult result;
  const std::size_t n = base_.radius.size();
  std::vector<double> rhs(mobile_dofs()), ux(n, 0.0), uy(n, 0.0), ut(n, 0.0);
  // Round-off floor: a position is known to one ulp of the largest coordinate, which
  // makes an error of k_n ulp in a contact force; no iteration gets below a few of those.
  double coordinate = 0.0;
  for (std::size_t i = 0; i < n; ++i) coordinate = std::max({coordinate, std::fabs(s.x[i]), std::fabs(s.y[i])});
  const double floor = 16.0 * std::max(params_.contact.k_n, params_.contact.k_t) * coordinate *
                       std::numeric_limits<double>::epsilon();
  result.tolerance = std::max(tolerance, floor);
  // Newton with every contact's regime (stick or slide) frozen, so that the equations
  // are smooth; then sticking contacts found beyond the cap are switched to sliding and
  // Newton runs again (at most 5 rounds). Sliding contacts stay sliding.
  // With `frozen` given, those regimes are kept throughout (one round).
  s.slip = frozen ? *frozen : regimes(s);
  for (int round = 0; round < (frozen ? 1 : 5); ++round) {
  result.converged = false;
  double previous = std::numeric_limits<double>::infinity();
  int stalled = 0;
  for (;;) {
    const StaticForces f = forces(s, ext_fx, ext_fy);
    result.max_residual = 0.0;
    for (std::uint32_t i : mobile_) {
      const double r = std::max({std::fabs(f.fx[i]), std::fabs(f.fy[i]), std::fabs(f.torque[i]) / base_.radius[i]});
      result.max_residual = std::max(result.max_residual, r);
    }
    if (!std::isfinite(result.max_residual))
      throw Error::internal("static equilibrium iterations diverged (non-finite forces)");
    if (result.max_residual <= result.tolerance) {
      result.converged = true;
      break;
    }
    // Newton converges quadratically; an iteration that does not halve the residual means
    // a contact changed regime (stick <-> slip: the reused factorization is then wrong for
    // it, so switch to fresh Jacobians) or, three times in a row, round-off has taken over.
    if (result.iterations >= max_iterations * (round + 1)) break;
    if (!(result.max_residual < 0.5 * previous)) {
      reuse = false;
      if (++stalled == 3) break;
    } else {
      stalled = 0;
    }
    previous = result.max_residual;
    ++result.iterations;
    for (std::uint32_t i : mobile_) {  // J d = -G
      const auto d = static_cast<std::size_t>(dof_of_[i]);
      rhs[d] = -f.fx[i];
      rhs[d + 1] = -f.fy[i];
      rhs[d + 2] = -f.torque[i];
    }
    // Full Newton (a new Jacobian each iteration), or modified Newton on the factorization
    // of factorize(): linear convergence at the rate |J - J_ref| / |J|, tiny in the linear regime.
    solve(reuse && reference_lu_ ? *reference_lu_ : *factor(s), rhs);
    for (std::uint32_t i : mobile_) {
      const auto d = static_cast<std::size_t>(dof_of_[i]);
      ux[i] = rhs[d];
      uy[i] = rhs[d + 1];
      ut[i] = rhs[d + 2];
    }
    displace(s, ux, uy, ut);
  }
  bool switched = false;
  for (std::size_t k = 0; k < contacts_.size() && !frozen; ++k) {
    if (s.slip[k] != 0) continue;
    const ContactGeometry g = geometry(contacts_[k], s, k, base_.radius, params_.contact);
    if (std::fabs(g.f_t) > params_.contact.mu * std::max(g.f_n, 0.0)) {
      s.slip[k] = g.f_t < 0.0 ? -1 : 1;
      switched = true;
    }
  }
  if (!switched) break;
  }
  // Sliding springs sit exactly at the cap (displace truncated them): the natural law
  // gives the same forces from here on.
  s.slip.clear();

  // Is the network still the one the forces assume?
  const StaticForces f = forces(s, ext_fx, ext_fy);
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    if (!(f.overlap[k] > 0.0)) ++result.opened;
    if (!(std::fabs(f.f_t[k]) < params_.contact.mu * f.f_n[k])) ++result.at_coulomb;
  }
  for (std::size_t k = 0; k < base_.pairs.size(); ++k) {
    const dem::ContactRecord& r = base_.pairs[k];
    if (r.touching || (base_.fixed[r.i] && base_.fixed[r.j])) continue;
    const double dx = s.x[r.j] - s.x[r.i] + r.shift;
    const double dy = s.y[r.j] - s.y[r.i] + (pair_shift_y_.empty() ? 0.0 : pair_shift_y_[k]);
    const double reach = base_.radius[r.i] + base_.radius[r.j];
    if (dx * dx + dy * dy < reach * reach) ++result.new_overlaps;
  }
  return result;
}

void StaticNetwork::write_back(const StaticState& s, const std::vector<double>& ext_fx,
                               const std::vector<double>& ext_fy, dem::EngineSnapshot& snapshot) const {
  if (snapshot.radius.size() != base_.radius.size() || snapshot.pairs.size() != base_.pairs.size())
    throw Error::internal("write_back into a snapshot of another packing");
  snapshot.x[0] = s.x;
  snapshot.y[0] = s.y;
  snapshot.theta[0] = s.theta;
  for (int k = 1; k < 4; ++k) {
    std::fill(snapshot.x[k].begin(), snapshot.x[k].end(), 0.0);
    std::fill(snapshot.y[k].begin(), snapshot.y[k].end(), 0.0);
    std::fill(snapshot.theta[k].begin(), snapshot.theta[k].end(), 0.0);
  }
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    dem::ContactRecord& r = snapshot.pairs[contacts_[k].pair_index];
    r.xi = s.xi[k];
    r.sliding = 0;
  }
  snapshot.sliding = 0;
  const StaticForces f = forces(s, ext_fx, ext_fy);
  snapshot.fx = f.fx;
  snapshot.fy = f.fy;
  snapshot.torque = f.torque;
  for (std::size_t i = 0; i < snapshot.radius.size(); ++i)  // the engine's forces leave out gravity
    if (!snapshot.fixed[i]) snapshot.fy[i] += mass_[i] * params_.gravity;
  snapshot.external_fx = ext_fx;
  snapshot.external_fy = ext_fy;
}

double mean_grain_weight(const dem::EngineSnapshot& s, const dem::EngineParams& model) {
  double w = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.radius.size(); ++i)
    if (!s.fixed[i]) {
      w += model.density * dem::pi * s.radius[i] * s.radius[i] * model.gravity;
      ++n;
    }
  return n > 0 ? w / static_cast<double>(n) : 0.0;
}

PolishResult polish_snapshot(dem::EngineSnapshot& snapshot, const dem::EngineParams& model, double tolerance,
                             int extra_rounds) {
  const std::vector<double> ext_fx = snapshot.external_fx, ext_fy = snapshot.external_fy;
  for (int round = 0;; ++round) {
    const StaticNetwork net(snapshot, model);
    StaticState s = net.state();
    const PolishResult polish = net.polish(s, ext_fx, ext_fy, tolerance);
    net.write_back(s, ext_fx, ext_fy, snapshot);
    if (polish.converged && polish.network_intact()) return polish;
    if (round == extra_rounds || (!polish.converged && polish.network_intact())) return polish;
    for (dem::ContactRecord& r : snapshot.pairs) {
      if (snapshot.fixed[r.i] && snapshot.fixed[r.j]) continue;
      const double dx = snapshot.x[0][r.j] - snapshot.x[0][r.i] + r.shift;
      const double dy = snapshot.y[0][r.j] - snapshot.y[0][r.i];
      const double reach = snapshot.radius[r.i] + snapshot.radius[r.j];
      const bool overlaps = dx * dx + dy * dy < reach * reach;
      if (overlaps != (r.touching != 0)) {
        r.touching = overlaps ? 1 : 0;
        r.xi = 0.0;
        r.sliding = 0;
      }
    }
  }
}

}  // namespace gsr::response
