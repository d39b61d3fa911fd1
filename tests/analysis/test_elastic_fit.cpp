// The nu fit on synthetic data: profiles from the theory at a known nu plus Gaussian
// noise of the size of real error bars are fitted back within the reported uncertainty,
// and that uncertainty matches the spread of fits over noise realisations. Also the
// coarse-graining of a single bottom force.
#include <doctest/doctest.h>

#include <cmath>

#include "analysis/coarse_grain.hpp"
#include "analysis/elastic_fit.hpp"
#include "core/rng.hpp"

using namespace gsr::analysis;

namespace {

// The paper's geometry in units of h: W = 4.3 h, l = 0.4 h, grid x/h in [-2, 2] by 0.05.
MeasuredProfile synthetic(double nu, double theta_deg, double noise_over_h, gsr::RandomStream& rng) {
  MeasuredProfile p;
  p.theta_deg = theta_deg;
  p.h = 20.0;
  p.window = 0.4 * p.h;
  p.period = 4.3 * p.h;
  for (int k = -40; k <= 40; ++k) p.x.push_back(0.05 * k * p.h);
  theory_profile(p, nu, p.zz, p.xz);
  const double se = noise_over_h / p.h;
  for (std::size_t k = 0; k < p.x.size(); ++k) {
    p.zz[k] += se * rng.normal();
    p.xz[k] += se * rng.normal();
    p.se_zz.push_back(se);
    p.se_xz.push_back(se);
  }
  return p;
}

}  // namespace

TEST_CASE("nu is fitted back from noisy synthetic profiles within its uncertainty") {
  gsr::RandomStream rng(42);
  // Error bars of the size of the paper-scale data: ~0.01 in h sigma / F0.
  double sum = 0.0, sum2 = 0.0, se_mean = 0.0;
  const int trials = 12;
  for (int t = 0; t < trials; ++t) {
    const std::vector<MeasuredProfile> data{synthetic(0.28, 0.0, 0.01, rng), synthetic(0.28, 45.0, 0.01, rng)};
    const NuFit f = fit_nu(data, 0.0, 0.49);
    CHECK(std::fabs(f.nu - 0.28) < 4.0 * f.se_curvature);
    CHECK(f.chi2_per_dof == doctest::Approx(1.0).epsilon(0.35));
    CHECK_FALSE(f.at_bound);
    sum += f.nu;
    sum2 += f.nu * f.nu;
    se_mean += f.se_curvature / trials;
  }
  const double mean = sum / trials, spread = std::sqrt((sum2 / trials - mean * mean) * trials / (trials - 1.0));
  MESSAGE("fits: mean nu " << mean << ", spread " << spread << ", mean curvature error " << se_mean);
  CHECK(std::fabs(mean - 0.28) < 3.0 * se_mean / std::sqrt(double(trials)) + 1e-4);
  CHECK(spread > 0.4 * se_mean);
  CHECK(spread < 2.5 * se_mean);
}

TEST_CASE("coarse-graining: one bottom force gives a box of height F/(F0 l), periodic windows") {
  SampleResponses s;
  s.overloads = 1;
  s.bottom_grains = 2;
  s.width = 10.0;
  s.force = 2.0;
  s.offset = {0.0, 4.9};  // the second one sits near +W/2, i.e. also near -W/2
  s.dfx = {0.5, 0.0};
  s.dfy = {-2.0, -1.0};
  const auto grid = symmetric_grid(5.0, 0.5);
  const Profile p = coarse_grain({s}, 2.0, grid);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const double x = grid[k];
    const double expect_zz = (std::fabs(x) < 1.0 ? 2.0 : 0.0) / (2.0 * 2.0) +
                             (std::fabs(std::remainder(4.9 - x, 10.0)) < 1.0 ? 1.0 : 0.0) / (2.0 * 2.0);
    CHECK(p.sigma_zz[k] == doctest::Approx(expect_zz));
    CHECK(p.sigma_xz[k] == doctest::Approx(std::fabs(x) < 1.0 ? 0.5 / 4.0 : 0.0));
  }
  CHECK(p.overloads == 1);
}
