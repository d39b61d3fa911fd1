// The static network: its Jacobian against finite differences of its own forces, the
// polish reaching exact equilibrium (sum rules to round-off), an analytic two-support
// case, and the consistency of its forces with the engine's at rest.
#include <doctest/doctest.h>

#include <cmath>
#include <algorithm>
#include <random>
#include <string>

#include "helpers.hpp"
#include "response/sparse_lu.hpp"
#include "response/static_network.hpp"

using namespace gsr;
using namespace gsr::response;

namespace {

// 60 discs dropped on a bottom line and run until nearly at rest.
// With a normal law, lever arm and tangential law other than the paper's if given (the
// pile settled by that law). at_rest: required to come to rest within 400,000 steps (a
// pile of soft Mindlin springs and radius arms keeps rocking longer: the Jacobian, the
// derivative of the forces at any state, needs only its contact network).
dem::EngineSnapshot settled_snapshot(dem::EngineParams& params, std::uint8_t normal_law = 0,
                                     dem::LeverArm lever = dem::LeverArm::overlap_midpoint,
                                     std::uint8_t tangential_law = 0, bool at_rest = true) {
  const dem::Packing p = dem::test::grid_packing(60, 12.0, 2.05, 2.2, 0.05, 11);
  params = dem::test::paper_params(p);
  params.contact.normal_law = normal_law;
  params.contact.lever = lever;
  params.contact.tangential_law = tangential_law;
  dem::Engine e(p, params);
  for (int block = 0; block < 200 && !(block > 20 && e.kinetic_energy() < 1e-9 * e.total_weight()); ++block)
    e.run(2000);
  if (at_rest) REQUIRE(e.kinetic_energy() < 1e-9 * e.total_weight());
  REQUIRE(e.touching_contacts() > 60);
  return e.snapshot();
}

std::vector<double> zeros(std::size_t n) { return std::vector<double>(n, 0.0); }

// max |dG/du u + f| / max |f| for the linear response u to arbitrary forces f: K u = f, so
// G(s + e u) - G(s - e u) = -2 e f if the Jacobian is the derivative of the forces.
double jacobian_error(const dem::EngineSnapshot& snap, const dem::EngineParams& params, double amplitude = 1e-6) {
  const StaticNetwork net(snap, params);
  const StaticState s = net.state();
  const std::size_t n = snap.radius.size();
  std::mt19937_64 g(3);
  std::vector<double> fx(n, 0.0), fy(n, 0.0), ux, uy, ut;
  for (std::size_t i = 0; i < n; ++i)
    if (!snap.fixed[i]) {
      fx[i] = dem::test::uniform(g) - 0.5;
      fy[i] = dem::test::uniform(g) - 0.5;
    }
  net.linear_response(s, fx, fy, ux, uy, ut);
  double u_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) u_max = std::max({u_max, std::fabs(ux[i]), std::fabs(uy[i])});
  const double eps = amplitude / u_max;  // the largest displacement (radii 0.5 .. 1)
  auto scaled = [&](double e) {
    std::vector<double> a(n), b(n), c(n);
    for (std::size_t i = 0; i < n; ++i) {
      a[i] = e * ux[i];
      b[i] = e * uy[i];
      c[i] = e * ut[i];
    }
    StaticState t = s;
    net.displace(t, a, b, c);
    return net.forces(t, zeros(n), zeros(n));
  };
  const StaticForces plus = scaled(eps), minus = scaled(-eps);
  double err = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (snap.fixed[i]) continue;
    const double gx = (plus.fx[i] - minus.fx[i]) / (2 * eps), gy = (plus.fy[i] - minus.fy[i]) / (2 * eps);
    const double gt = (plus.torque[i] - minus.torque[i]) / (2 * eps);
    err = std::max({err, std::fabs(gx + fx[i]), std::fabs(gy + fy[i]), std::fabs(gt)});
    scale = std::max({scale, std::fabs(fx[i]), std::fabs(fy[i])});
  }
  return err / scale;
}

}  // namespace

TEST_CASE("The Jacobian of the static forces matches central finite differences") {
  dem::EngineParams params;
  const dem::EngineSnapshot snap = settled_snapshot(params);
  REQUIRE(StaticNetwork(snap, params).contacts().size() > 60);
  const double err = jacobian_error(snap, params);
  MESSAGE("max |dG/du u + f| / max |f| = " << err);
  CHECK(err < 1e-5);
}

TEST_CASE("The Jacobian matches finite differences for every normal law, tangential law and lever arm") {
  for (const auto lever : {dem::LeverArm::overlap_midpoint, dem::LeverArm::radius})
    for (std::uint8_t law = 0; law < dem::NormalLaws::size; ++law)
      for (std::uint8_t tangential = 0; tangential < dem::TangentialLaws::size; ++tangential) {
        dem::EngineParams params;
        const dem::EngineSnapshot snap = settled_snapshot(params, law, lever, tangential, false);  // settled by this law
        const double err = jacobian_error(snap, params);
        const std::string arm = lever == dem::LeverArm::radius ? "radius" : "midpoint";
        MESSAGE(arm << " arm, normal law " << dem::normal_law_name(law) << ", tangential law "
                    << dem::part_name(dem::TangentialLaws{}, tangential) << ": max |dG/du u + f| / max |f| = " << err);
        CHECK(err < 1e-5);
      }
}

TEST_CASE("The polish reaches static equilibrium: the bottom carries the weight to round-off") {
  dem::EngineParams params;
  const dem::EngineSnapshot snap = settled_snapshot(params);
  const StaticNetwork net(snap, params);
  StaticState s = net.state();
  const std::size_t n = snap.radius.size();
  double weight = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (!snap.fixed[i]) weight += params.density * dem::pi * snap.radius[i] * snap.radius[i] * params.gravity;
  const double mean_weight = weight / double(snap.radius.size() - std::count(snap.fixed.begin(), snap.fixed.end(), 1));

  const auto before = net.forces(s, zeros(n), zeros(n));
  double residual0 = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (!snap.fixed[i]) residual0 = std::max({residual0, std::fabs(before.fx[i]), std::fabs(before.fy[i])});
  const PolishResult r = net.polish(s, zeros(n), zeros(n), 1e-12 * mean_weight);
  MESSAGE("tolerance used: " << r.tolerance / mean_weight << " mean weights");
  MESSAGE("residual " << residual0 / mean_weight << " -> " << r.max_residual / mean_weight << " mean weights in "
                      << r.iterations << " iterations");
  CHECK(r.converged);
  CHECK(r.iterations <= 5);
  CHECK(r.network_intact());

  const auto after = net.forces(s, zeros(n), zeros(n));
  double bx = 0.0, by = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (snap.fixed[i]) {
      bx += after.fx[i];
      by += after.fy[i];
    }
  CHECK(std::fabs(by + weight) < 1e-11 * weight);
  CHECK(std::fabs(bx) < 1e-11 * weight);
}

TEST_CASE("The static forces at rest are the engine's forces") {
  dem::EngineParams params;
  dem::EngineSnapshot snap = settled_snapshot(params);
  const StaticNetwork net(snap, params);
  StaticState s = net.state();
  const std::size_t n = snap.radius.size();
  net.polish(s, zeros(n), zeros(n), 1e-12);
  net.write_back(s, zeros(n), zeros(n), snap);
  // One engine step from the written-back state: at rest, no dashpot, the same forces.
  dem::Engine e(snap, params);
  e.step();
  double diff = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    diff = std::max({diff, std::fabs(e.force_x()[i] - snap.fx[i]), std::fabs(e.force_y()[i] - snap.fy[i])});
    scale = std::max(scale, std::fabs(snap.fy[i]));
  }
  MESSAGE("engine vs static forces after one step: " << diff / scale << " of the largest force");
  CHECK(diff < 1e-9 * scale);
  CHECK(e.kinetic_energy() < 1e-20 * e.total_weight());
}

TEST_CASE("A disc on two supports: each carries half the vertical load, exactly") {
  // Fixed discs of radius 1 at x = 1 and 3 (W = 6), a mobile disc of radius 1 above
  // the gap, slightly pressed in; a vertical force F on it.
  dem::Packing p;
  p.width = 6.0;
  p.add(1.0, 1.0, 0.0, true);
  p.add(1.0, 3.0, 0.0, true);
  p.add(1.0, 2.0, std::sqrt(3.0) - 1e-3, false);
  dem::EngineParams params = dem::test::paper_params(p);
  params.contact.k_n = 1000.0;
  params.contact.k_t = 500.0;
  params.dt = dem::pi * std::sqrt(0.5 * dem::pi / params.contact.k_n) / 50.0;
  const dem::Engine e(p, params);
  const dem::EngineSnapshot snap = e.snapshot();
  const StaticNetwork net(snap, params);
  REQUIRE(net.contacts().size() == 2);
  StaticState s = net.state();
  const double F = 2.0, weight = params.density * dem::pi * params.gravity;
  std::vector<double> fx(3, 0.0), fy(3, 0.0);
  fy[2] = -F;
  const PolishResult r = net.polish(s, fx, fy, 1e-13);
  REQUIRE(r.converged);
  const auto f = net.forces(s, fx, fy);
  CHECK(f.fy[0] == doctest::Approx(-(F + weight) / 2).epsilon(1e-13));
  CHECK(f.fy[1] == doctest::Approx(-(F + weight) / 2).epsilon(1e-13));
  CHECK(f.fx[0] == doctest::Approx(-f.fx[1]).epsilon(1e-13));
  CHECK(std::fabs(s.x[2] - 2.0) < 1e-14);  // symmetric: no sideways motion, no rotation
  CHECK(std::fabs(s.theta[2]) < 1e-14);
}

TEST_CASE("A singular stiffness matrix is its own kind of internal error") {
  // [[1, 1], [1, 1]] by columns: rank 1.
  const int starts[] = {0, 2, 4}, rows[] = {0, 1, 0, 1};
  const double singular[] = {1.0, 1.0, 1.0, 1.0}, regular[] = {2.0, 1.0, 1.0, 2.0};
  CHECK_THROWS_AS(gsr::response::SparseLu(2, starts, rows, singular), gsr::response::SingularNetwork);
  try {
    gsr::response::SparseLu(2, starts, rows, singular);
  } catch (const gsr::Error& e) {
    CHECK(e.kind() == gsr::ErrorKind::internal);
    CHECK(std::string(e.what()).find("singular") != std::string::npos);
  }
  gsr::response::SparseLu lu(2, starts, rows, regular);
  std::vector<double> rhs = {3.0, 3.0};
  lu.solve(rhs);
  CHECK(rhs[0] == doctest::Approx(1.0));
  CHECK(rhs[1] == doctest::Approx(1.0));
}
