// An independent check of the orthotropic layer theory (orthotropic_layer.hpp,
// docs/elastic-theory.md section 11) by a finite-element solution of the same boundary-value
// problem: plane strain, period W in x, free top z = 0 loaded by a point force at x = 0,
// clamped bottom z = h, z downward. Nothing of the theory is reused: no Fourier modes, no
// transfer matrices, no kernels; the PDE is discretised directly with biquadratic (Q9)
// elements and solved with a sparse Cholesky factorisation. Only the problem statement is
// shared: the constitutive law, the boundary conditions and the sign of the reported
// bottom force (the force per length the layer exerts on the bottom, sigma_zz downward,
// sigma_xz along +x).
//
// The same solver with one set of constants per element row checks the stacked layers
// (graded elasticity) on two very different two-layer media.
//
// Checks, for two strongly anisotropic media (one with C11 > C33, one with C33 > C11) and
// theta = 0 and 45 degrees:
//  - the bottom reactions balance the point force to round-off;
//  - the FE windowed bottom stress converges to the theory under refinement, at the rate
//    of the element, and agrees with it on the finer mesh to a small fraction of the peak;
//  - the FE profile is far (>> the FE error) from the isotropic theory at any Poisson
//    ratio, so this test does tell an orthotropic layer from an isotropic one.
#include <doctest/doctest.h>

#include <Eigen/Sparse>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "analysis/elastic_layer.hpp"
#include "analysis/orthotropic_layer.hpp"
#include "stress_difference.hpp"

using namespace gsr::analysis;

namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;
constexpr double kDeg = kPi / 180.0;
constexpr double kH = 1.0;       // layer thickness
constexpr double kW = 4.3;       // period, the simulations' geometry
constexpr double kWindow = 0.4;  // the data's window, 0.4 h

// Stiff horizontally and soft in shear; and stiffer vertically than horizontally.
constexpr OrthotropicConstants kStiffX{4.0, 0.6, 1.0, 0.25};
constexpr OrthotropicConstants kStiffZ{1.0, 0.3, 2.5, 0.8};

using SpMat = Eigen::SparseMatrix<double>;

// Q9 finite elements on a uniform mesh of nx x nz square elements of size e = W / nx = h / nz
// (e must divide both W and h, and the window, see windowed()). Node (i, j): column i =
// 0 .. 2 nx - 1 at x = i e / 2 (column 2 nx is column 0: periodicity), row j = 0 .. 2 nz at
// z = j e / 2 (row 0 the loaded top, row 2 nz the clamped bottom). The bottom row carries no
// unknowns; the stiffness is split into K_ff (free rows and columns, factorised once) and
// K_bf (bottom rows, free columns), which gives the reactions r_b = K_bf u_f (u_b = 0).
struct LayerFE {
  int nx, nz;
  double e;
  SpMat K_bf;
  Eigen::SimplicialLDLT<SpMat> K_ff;

  int cols() const { return 2 * nx; }
  // Dof of component c (0: x, 1: z) at node (i, j); free dofs for j < 2 nz, else bottom dofs.
  int dof(int i, int j, int c) const {
    const int col = ((i % cols()) + cols()) % cols();
    return 2 * ((j < 2 * nz ? j : 0) * cols() + col) + c;
  }

  // The element stiffness of a square element of side e with constants C: 3x3 Gauss, exact
  // here (the integrand is of degree 4 in each coordinate). B maps the 18 nodal
  // displacements to (e_xx, e_zz, gamma_xz = 2 e_xz); node n = 3 b + a sits at (s, t) =
  // (a - 1, b - 1).
  static std::array<std::array<double, 18>, 18> element_stiffness(const OrthotropicConstants& C, double e) {
    const std::array<double, 3> gp{-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, gw{5.0 / 9, 8.0 / 9, 5.0 / 9};
    auto L = [](int a, double s) { return a == 0 ? 0.5 * s * (s - 1) : a == 1 ? 1 - s * s : 0.5 * s * (s + 1); };
    auto dL = [](int a, double s) { return a == 0 ? s - 0.5 : a == 1 ? -2 * s : s + 0.5; };
    const double D[3][3] = {{C.c11, C.c13, 0}, {C.c13, C.c33, 0}, {0, 0, C.c55}};
    const double jac = e / 2;  // dx/ds = dz/dt
    std::array<std::array<double, 18>, 18> Ke{};
    for (int g = 0; g < 3; ++g)
      for (int k = 0; k < 3; ++k) {
        double B[3][18] = {};
        for (int b = 0; b < 3; ++b)
          for (int a = 0; a < 3; ++a) {
            const double Nx = dL(a, gp[g]) * L(b, gp[k]) / jac, Nz = L(a, gp[g]) * dL(b, gp[k]) / jac;
            const int n = 3 * b + a;
            B[0][2 * n] = Nx;
            B[1][2 * n + 1] = Nz;
            B[2][2 * n] = Nz;
            B[2][2 * n + 1] = Nx;
          }
        const double w = gw[g] * gw[k] * jac * jac;
        for (int p = 0; p < 18; ++p)
          for (int q = 0; q < 18; ++q)
            for (int r = 0; r < 3; ++r)
              for (int s = 0; s < 3; ++s) Ke[p][q] += w * B[r][p] * D[r][s] * B[s][q];
      }
    return Ke;
  }

  // The constants of element row ez (z from ez e to (ez + 1) e, downward): those of the
  // stack's layer (listed from the bottom up) that holds the row; its interfaces must lie on
  // element boundaries.
  OrthotropicConstants row_constants(const LayerStack& stack, int ez) const {
    double below = 0.0;  // height of the current layer's bottom above the clamp
    const double height = kH - (ez + 0.5) * e;  // the row's centre above the clamp
    for (const OrthotropicLayer& layer : stack) {
      const double edge = (below + layer.h) / e;
      REQUIRE(std::fabs(edge - std::round(edge)) < 1e-9);  // interfaces on element boundaries
      if (height < below + layer.h) return layer.c;
      below += layer.h;
    }
    FAIL("the stack is thinner than the layer");
    return {};
  }

  LayerFE(const LayerStack& stack, int nx_) : nx(nx_), nz(static_cast<int>(std::lround(nx_ * kH / kW))), e(kW / nx_) {
    std::vector<Eigen::Triplet<double>> ff, bf;
    for (int ez = 0; ez < nz; ++ez) {
      const auto Ke = element_stiffness(row_constants(stack, ez), e);
      for (int ex = 0; ex < nx; ++ex)
        for (int p = 0; p < 18; ++p) {
          const int pi = 2 * ex + (p / 2) % 3, pj = 2 * ez + p / 6;
          for (int q = 0; q < 18; ++q) {
            const int qi = 2 * ex + (q / 2) % 3, qj = 2 * ez + q / 6;
            if (qj == 2 * nz) continue;  // a bottom node: u = 0, drops out
            (pj == 2 * nz ? bf : ff).emplace_back(dof(pi, pj, p % 2), dof(qi, qj, q % 2), Ke[p][q]);
          }
        }
    }
    const int nfree = 2 * cols() * 2 * nz;
    SpMat Kff(nfree, nfree);
    Kff.setFromTriplets(ff.begin(), ff.end());
    K_bf.resize(2 * cols(), nfree);
    K_bf.setFromTriplets(bf.begin(), bf.end());
    K_ff.compute(Kff);
    REQUIRE(std::fabs(nz * e - kH) < 1e-12);  // square elements fill the layer exactly
    REQUIRE(K_ff.info() == Eigen::Success);
  }

  // The nodal forces the layer exerts on the bottom (x, z components per bottom column),
  // for the point force F0 at angle theta applied as a nodal force at the top node x = 0.
  // The support exerts r_b = K_bf u_f on the layer; the layer exerts -r_b on the bottom.
  Eigen::VectorXd bottom_forces(double theta, double F0) const {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(K_bf.cols());
    f[dof(0, 0, 0)] = F0 * std::sin(theta);
    f[dof(0, 0, 1)] = F0 * std::cos(theta);
    const Eigen::VectorXd u = K_ff.solve(f);
    return -(K_bf * u);
  }

  // The window means (1/l) integral over [xc - l/2, xc + l/2] of the bottom force per
  // length, at centres xc with window edges on element boundaries. Nodal reactions are the
  // consistent forces R_i = integral N_i t dx of the traction t, not point samples of it:
  // the traction is recovered as the piecewise quadratic t_h with M t_h = R (M the periodic
  // mass matrix of the bottom edge), whose window integral is then exact by Simpson's rule
  // on each element. This is what the theory's window mean is, with no ambiguity about how
  // much of a reaction at a window edge belongs to the window.
  std::vector<BottomStress> windowed(const Eigen::VectorXd& R, const std::vector<double>& xc) const {
    const int n = cols();
    std::vector<Eigen::Triplet<double>> m;
    const double Me[3][3] = {{4, 2, -1}, {2, 16, 2}, {-1, 2, 4}};
    for (int ex = 0; ex < nx; ++ex)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) m.emplace_back((2 * ex + a) % n, (2 * ex + b) % n, Me[a][b] * e / 30);
    SpMat M(n, n);
    M.setFromTriplets(m.begin(), m.end());
    Eigen::SimplicialLDLT<SpMat> Mf(M);
    Eigen::MatrixXd Rm(n, 2);
    for (int i = 0; i < n; ++i) Rm.row(i) << R[2 * i + 1], R[2 * i];  // (zz, xz)
    const Eigen::MatrixXd t = Mf.solve(Rm);
    const int per_window = static_cast<int>(std::lround(kWindow / e));
    std::vector<BottomStress> out;
    for (const double x : xc) {
      const long first = std::lround((x - kWindow / 2) / e);
      REQUIRE(std::fabs(first * e - (x - kWindow / 2)) < 1e-9);  // edges on element boundaries
      Eigen::RowVector2d sum = Eigen::RowVector2d::Zero();
      for (long k = first; k < first + per_window; ++k) {
        const int i = static_cast<int>(((2 * k) % n + n) % n);
        sum += e / 6 * (t.row(i) + 4 * t.row((i + 1) % n) + t.row((i + 2) % n));
      }
      out.push_back({sum[0] / kWindow, sum[1] / kWindow});
    }
    return out;
  }
};

// Window centres x/h in [-2, 2], on element boundaries of every mesh used (e = 0.1 / 2^k).
std::vector<double> centres() {
  std::vector<double> x;
  for (int k = -20; k <= 20; ++k) x.push_back(0.1 * k);
  return x;
}

// The FE window means of both load angles on one mesh, and the total bottom force.
struct FeResult {
  std::vector<BottomStress> s[2];  // theta = 0, 45 degrees
  double total_x[2], total_z[2];
};
constexpr double kTheta[2] = {0.0, 45.0 * kDeg};

FeResult solve(const LayerStack& stack, int nx) {
  const LayerFE fe(stack, nx);  // one factorisation, two load cases
  FeResult r;
  for (int k = 0; k < 2; ++k) {
    const Eigen::VectorXd R = fe.bottom_forces(kTheta[k], 1.0);
    r.total_x[k] = r.total_z[k] = 0;
    for (int i = 0; i < fe.cols(); ++i) r.total_x[k] += R[2 * i], r.total_z[k] += R[2 * i + 1];
    r.s[k] = fe.windowed(R, centres());
  }
  return r;
}

// Meshes: element size e = 0.1 h and 0.05 h (43 x 10 and 86 x 20 Q9 elements).
constexpr int kCoarse = 43, kFine = 86;

}  // namespace

TEST_CASE("FE: the bottom reactions balance the point force") {
  for (const auto& C : {kStiffX, kStiffZ})
    for (const int nx : {kCoarse, kFine}) {
      const FeResult r = solve({{C, kH}}, nx);
      for (int k = 0; k < 2; ++k) {
        INFO("C11 = " << C.c11 << ", nx = " << nx << ", theta = " << kTheta[k] / kDeg);
        // Round-off only: observed <= 4e-12 (it grows with the condition number of K).
        CHECK(std::fabs(r.total_z[k] - std::cos(kTheta[k])) < 1e-10);
        CHECK(std::fabs(r.total_x[k] - std::sin(kTheta[k])) < 1e-10);
      }
    }
}

// Observed max |FE - theory| over x/h in [-2, 2], both components, F0 = h = 1 (peaks of
// sigma_zz 0.66 .. 0.91):
//   kStiffX  theta = 0:  2.5e-4 (e = 0.1), 2.8e-5 (e = 0.05), 2.6e-6 (e = 0.025)
//   kStiffX  theta = 45: 3.4e-4,           3.3e-5,            2.7e-6
//   kStiffZ  theta = 0:  3.0e-5,           4.5e-6,            6.4e-7
//   kStiffZ  theta = 45: 7.6e-5,           9.3e-6,            1.2e-6
// i.e. a factor 6.5 .. 12 per halving of e, about third order (the Q9 energy norm converges
// at second order; the reactions, a smooth functional far from the load, converge faster).
// Hence the asserted factor > 5 between the two meshes (a factor 4 would be second order
// only), and on the fine mesh the bound 1e-4: twice the largest coarse error divided by the
// smallest observed factor, 2 x 3.4e-4 / 6.5, i.e. 1.1e-4 .. 1.5e-4 of the peak.
TEST_CASE("FE: the windowed bottom stress converges to the orthotropic theory") {
  const auto x = centres();
  for (const auto& C : {kStiffX, kStiffZ}) {
    const FeResult coarse = solve({{C, kH}}, kCoarse), fine = solve({{C, kH}}, kFine);
    for (int k = 0; k < 2; ++k) {
      const auto theory = bottom_stress(OrthotropicLayer{C, kH}, kTheta[k], 1.0, x, kWindow, kW);
      const double ec = max_diff(coarse.s[k], theory), ef = max_diff(fine.s[k], theory);
      INFO("C11 = " << C.c11 << ", theta = " << kTheta[k] / kDeg << ": max |FE - theory| = " << ec << " (e = 0.1 h), "
                    << ef << " (e = 0.05 h)");
      CHECK(ec > 5 * ef);
      CHECK(ef < 1e-4);
      // The theory lies within the FE's own error estimate: closer to the fine solution than
      // the coarse one is (for a factor r per halving, ef = |coarse - fine| / (r - 1)).
      CHECK(ef < 0.5 * max_diff(coarse.s[k], fine.s[k]));
    }
  }
}

// Observed: the closest isotropic profiles (nu = -0.20, 0.44, -0.08, -0.46 for kStiffX and
// kStiffZ at theta = 0, 45) still differ from the FE by 0.078, 0.138, 0.076, 0.127, i.e.
// 2500 .. 17000 times the FE error on the fine mesh.
TEST_CASE("FE: an orthotropic layer is far from every isotropic one") {
  const auto x = centres();
  for (const auto& C : {kStiffX, kStiffZ}) {
    const FeResult fine = solve({{C, kH}}, kFine);
    for (int k = 0; k < 2; ++k) {
      const double fe_error =
          max_diff(fine.s[k], bottom_stress(OrthotropicLayer{C, kH}, kTheta[k], 1.0, x, kWindow, kW));
      // The isotropic theory closest to the FE profile over the whole plane-strain range
      // -1 < nu <= 0.5: a grid in nu, refined around its best point.
      auto dist = [&](double nu) {
        return max_diff(fine.s[k], bottom_stress(ElasticLayer{nu, kH}, kTheta[k], 1.0, x, kWindow, kW));
      };
      double best_nu = 0.5, best = dist(0.5);
      for (int i = -95; i < 50; ++i)
        if (const double d = dist(0.01 * i); d < best) best = d, best_nu = 0.01 * i;
      const double centre = best_nu;
      for (int i = -20; i <= 20; ++i)
        if (const double nu = std::clamp(centre + 0.0005 * i, -0.99, 0.5), d = dist(nu); d < best) best = d, best_nu = nu;
      INFO("C11 = " << C.c11 << ", theta = " << kTheta[k] / kDeg << ": best isotropic nu = " << best_nu
                    << ", max |FE - isotropic| = " << best << ", FE error " << fe_error);
      CHECK(best > 10 * fe_error);
      CHECK(best > 10 * 1e-4);  // also beyond ten times the asserted FE tolerance
    }
  }
}

namespace {

// Two layers welded together (listed from the bottom up): a soft, horizontally stiff top on
// a stiff bottom (kStiffX / 5 on kStiffZ: C33 contrast 12.5), and a stiff top on a soft
// bottom (3 kStiffZ on a near-isotropic layer: contrast 18.75).
const LayerStack kSoftTop{{kStiffZ, 0.6}, {{0.8, 0.12, 0.2, 0.05}, 0.4}};
const LayerStack kStiffTop{{{0.5, 0.1, 0.4, 0.3}, 0.7}, {{3.0, 0.9, 7.5, 2.4}, 0.3}};

}  // namespace

// Observed max |FE - theory| over x/h in [-2, 2], both components, F0 = h = 1:
//   soft top   theta = 0:  6.9e-4 (e = 0.1), 6.7e-5 (e = 0.05), 5.5e-6 (e = 0.025)
//   soft top   theta = 45: 6.1e-4,           5.7e-5,            4.4e-6
//   stiff top  theta = 0:  1.5e-5,           1.2e-6,            1.0e-7
//   stiff top  theta = 45: 1.5e-5,           1.9e-6,            2.5e-7
// a factor 8 .. 13 per halving, as for one layer: the same asserted factor > 5 and fine-mesh
// bound 1e-4. The homogeneous theory of either layer alone is 0.075 .. 0.41 away, more than
// 1000 times the fine FE error: the check tells the stack from its layers.
TEST_CASE("FE: the windowed bottom stress of two layers converges to the stacked theory") {
  const auto x = centres();
  for (const LayerStack* stack : {&kSoftTop, &kStiffTop}) {
    const FeResult coarse = solve(*stack, kCoarse), fine = solve(*stack, kFine);
    for (int k = 0; k < 2; ++k) {
      const auto theory = bottom_stress(*stack, kTheta[k], 1.0, x, kWindow, kW);
      const double ec = max_diff(coarse.s[k], theory), ef = max_diff(fine.s[k], theory);
      // Neither layer alone describes the stack: each homogeneous theory is far from the FE.
      const double lower = max_diff(fine.s[k], bottom_stress(OrthotropicLayer{stack->front().c, kH}, kTheta[k], 1.0, x, kWindow, kW));
      const double upper = max_diff(fine.s[k], bottom_stress(OrthotropicLayer{stack->back().c, kH}, kTheta[k], 1.0, x, kWindow, kW));
      INFO("top C33 = " << stack->back().c.c33 << ", theta = " << kTheta[k] / kDeg << ": max |FE - theory| = " << ec
                        << " (e = 0.1 h), " << ef << " (e = 0.05 h); each layer alone " << lower << ", " << upper);
      CHECK(ec > 5 * ef);
      CHECK(ef < 1e-4);
      CHECK(ef < 0.5 * max_diff(coarse.s[k], fine.s[k]));
      CHECK(lower > 100 * ef);
      CHECK(upper > 100 * ef);
    }
  }
}
