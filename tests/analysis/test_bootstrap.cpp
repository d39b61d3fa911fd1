// The bootstrap over samples of the elastic fits (analysis/bootstrap.hpp).
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "analysis/bootstrap.hpp"

using namespace gsr;
using analysis::MeasuredProfile;
using analysis::SampledProfile;

namespace {

// A one-point profile of `values` per sample (weights: overloads per sample).
SampledProfile one_point(const std::vector<double>& values, const std::vector<double>& weights,
                         const std::vector<std::int64_t>& numbers) {
  SampledProfile p;
  p.profile.x = {0.0};
  p.profile.zz = {0.0};
  p.profile.xz = {0.0};
  p.profile.se_zz = {1.0};
  p.profile.se_xz = {1.0};
  for (std::size_t k = 0; k < values.size(); ++k) {
    p.sample_zz.push_back({values[k]});
    p.sample_xz.push_back({-values[k]});
  }
  p.sample_weight = weights;
  p.sample_number = numbers;
  return p;
}

}  // namespace

TEST_CASE("bootstrap: a draw is the overload-weighted mean of the drawn samples, repeats counted again") {
  const SampledProfile p = one_point({1.0, 2.0, 4.0}, {1.0, 3.0, 2.0}, {1, 2, 3});
  const auto all = analysis::resampled({p}, {1, 2, 3});
  REQUIRE(all.size() == 1);
  CHECK(all[0].zz[0] == doctest::Approx((1.0 * 1 + 3.0 * 2 + 2.0 * 4) / 6.0));
  CHECK(all[0].xz[0] == doctest::Approx(-(1.0 * 1 + 3.0 * 2 + 2.0 * 4) / 6.0));
  CHECK(all[0].se_zz[0] == 1.0);  // the error bars are kept
  const auto twice = analysis::resampled({p}, {3, 3, 1});
  CHECK(twice[0].zz[0] == doctest::Approx((2.0 * 4 + 2.0 * 4 + 1.0 * 1) / 5.0));
}

TEST_CASE("bootstrap: a direction without the drawn samples empties the draw") {
  const SampledProfile a = one_point({1.0, 2.0}, {1.0, 1.0}, {1, 2});
  const SampledProfile b = one_point({5.0}, {1.0}, {2});  // sample 1 has no linear overload here
  CHECK(analysis::sample_numbers({a, b}) == std::vector<std::int64_t>{1, 2});
  CHECK(analysis::resampled({a, b}, {1, 1}).empty());
  CHECK(analysis::resampled({a, b}, {1, 2}).size() == 2);
}

TEST_CASE("bootstrap: the error of a mean is the standard error of the samples") {
  // 16 samples of equal weight: the bootstrap spread of the mean tends to
  // sqrt((n-1)/n) s / sqrt(n), s the sample standard deviation.
  std::vector<double> v, w;
  std::vector<std::int64_t> numbers;
  for (int k = 0; k < 16; ++k) {
    v.push_back(std::sin(1.7 * k) + 0.1 * k);
    w.push_back(1.0);
    numbers.push_back(k + 1);
  }
  double mean = 0.0;
  for (double x : v) mean += x / 16.0;
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double expected = std::sqrt(ss / 15.0) / 4.0 * std::sqrt(15.0 / 16.0);
  RandomStream rng(12345);
  const auto se = analysis::bootstrap_se({one_point(v, w, numbers)}, 4000, rng, 2,
                                         [](const std::vector<MeasuredProfile>& d) {
                                           return std::vector<double>{d[0].zz[0], 2.0 * d[0].xz[0]};
                                         });
  // 4000 draws: the spread itself is known to about 1/sqrt(2 * 4000) = 1.1 %.
  CHECK(se[0] == doctest::Approx(expected).epsilon(0.05));
  CHECK(se[1] == doctest::Approx(2.0 * expected).epsilon(0.05));
}

TEST_CASE("bootstrap: fewer than two resamples give no error, an impossible draw gives NaN") {
  const SampledProfile a = one_point({1.0, 2.0}, {1.0, 1.0}, {1, 2});
  RandomStream rng(1);
  const auto fit = [](const std::vector<MeasuredProfile>& d) { return std::vector<double>{d[0].zz[0]}; };
  CHECK(analysis::bootstrap_se({a}, 1, rng, 1, fit)[0] == 0.0);
  // A direction without any linear overload: every draw leaves it empty.
  const SampledProfile none = one_point({}, {}, {});
  CHECK(std::isnan(analysis::bootstrap_se({a, none}, 10, rng, 1, fit)[0]));
}
