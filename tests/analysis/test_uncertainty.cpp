// Calibrated estimates (analysis/uncertainty.hpp) and the peak estimators (profile_peaks.hpp).
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "analysis/profile_peaks.hpp"
#include "analysis/uncertainty.hpp"
#include "core/rng.hpp"

using namespace gsr::analysis;

TEST_CASE("uncertainty: error = replicate sd, bias = replicate mean - value") {
  const std::vector<double> reps{1.0, 2.0, 3.0, 4.0};  // mean 2.5, sd sqrt(5/3)
  const Estimate e = estimate_from_replicates(2.0, reps, 8);
  CHECK(e.bias == doctest::Approx(0.5));
  CHECK(e.error == doctest::Approx(std::sqrt(5.0 / 3.0)));
  CHECK(e.samples == 8);
  CHECK(estimate_from_replicates(2.0, {}, 8).error == 0.0);
  CHECK(std::isnan(estimate_from_replicates(2.0, reps, 3).error));  // too few samples for a calibrated error
}

TEST_CASE("uncertainty: a mean's factor is Student's sqrt((n - 1) / (n - 3)), none below 4 samples") {
  CHECK(mean_error_factor(8) == doctest::Approx(std::sqrt(7.0 / 5.0)));
  CHECK(mean_error_factor(24) == doctest::Approx(std::sqrt(23.0 / 21.0)));
  CHECK(std::isnan(mean_error_factor(3)));
}

TEST_CASE("uncertainty: the pull of a mean of 8 normal samples has sd 1 with the calibrated error") {
  gsr::RandomStream rng(7);
  double sum2 = 0.0;
  const int trials = 20000;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> x(8);
    for (double& v : x) v = rng.normal();
    double m = 0.0;
    for (double v : x) m += v / 8.0;
    double ss = 0.0;
    for (double v : x) ss += (v - m) * (v - m);
    const double se = std::sqrt(ss / 7.0 / 8.0) * mean_error_factor(8);
    sum2 += (m / se) * (m / se);
  }
  // 20000 pulls of a t_7 / 1.18 variable: the sd is known to about 1.5 %.
  CHECK(std::sqrt(sum2 / trials) == doctest::Approx(1.0).epsilon(0.05));
}

TEST_CASE("uncertainty: a ratio is resampled as a ratio") {
  const Estimate r = ratio_estimate(2.0, {2.0, 2.2, 1.8}, 8, 1.0, {1.0, 1.1, 0.9}, 24);
  CHECK(r.value == doctest::Approx(2.0));
  CHECK(r.error == doctest::Approx(0.0));  // every paired draw gives 2
  CHECK(r.samples == 8);                   // the smaller set's
}

TEST_CASE("peaks: the parabola finds a quadratic's vertex between grid points") {
  MeasuredProfile p;
  p.theta_deg = 45.0;
  p.h = 2.0;
  for (int k = -20; k <= 20; ++k) {
    const double x = 0.1 * k;
    p.x.push_back(x);
    p.zz.push_back(1.0 - (x - 0.234) * (x - 0.234));
    p.xz.push_back(-std::fmax(0.0, 0.5 - (x + 0.512) * (x + 0.512)));  // its largest |value| is a minimum
  }
  const Peaks k = raw_peaks(p);
  CHECK(k.zz_height == doctest::Approx(2.0 * 1.0));
  CHECK(k.zz_x == doctest::Approx(0.234 / 2.0));
  CHECK(k.xz_height == doctest::Approx(2.0 * 0.5));
  CHECK(k.xz_x == doctest::Approx(-0.512 / 2.0));
}

TEST_CASE("peaks: the vertical load's profile is symmetrised before its maxima are taken") {
  MeasuredProfile p;
  p.theta_deg = 0.0;
  p.h = 1.0;
  for (int k = -20; k <= 20; ++k) {
    const double x = 0.1 * k;
    p.x.push_back(x);
    p.zz.push_back(std::exp(-x * x) + 0.05 * x);       // odd noise on an even profile
    p.xz.push_back(x * std::exp(-x * x) + 0.02);       // even noise on an odd profile
  }
  const Peaks k = raw_peaks(p);
  CHECK(k.zz_x == doctest::Approx(0.0).epsilon(1e-12));
  CHECK(k.zz_height == doctest::Approx(1.0).epsilon(1e-3));  // the windowed parabola's offset on a Gaussian top: 1e-4
  CHECK(k.xz_x == doctest::Approx(std::sqrt(0.5)).epsilon(0.01));  // x e^{-x^2} peaks at 1/sqrt(2)
  CHECK(k.xz_height == doctest::Approx(std::sqrt(0.5) * std::exp(-0.5)).epsilon(0.01));
}

TEST_CASE("peaks: the raw position is the least-squares parabola's vertex, steady under grid-scale noise") {
  // A broad top with a zigzag of +-0.002 on every other grid point: the three-point vertex
  // follows the zigzag, the nine-point least-squares one averages it out.
  MeasuredProfile p;
  p.theta_deg = 45.0;
  p.h = 1.0;
  for (int k = -40; k <= 40; ++k) {
    const double x = 0.05 * k, zigzag = (k % 2 == 0 ? 0.002 : -0.002);
    p.x.push_back(x);
    p.zz.push_back(1.0 - (x - 0.234) * (x - 0.234) + zigzag);
    p.xz.push_back(0.0);
  }
  const Peaks k = raw_peaks(p);
  CHECK(std::fabs(k.zz_x - 0.234) < 0.005);
  const Peaks three = curve_peaks(p.x, p.zz, p.xz, p.h);  // the three-point parabola
  CHECK(std::fabs(three.zz_x - 0.234) > 0.02);
}

TEST_CASE("uncertainty: replicates widened about their mean by a mean's bootstrap factor") {
  CHECK(bootstrap_student_factor(8) == doctest::Approx(std::sqrt(8.0 / 5.0)));
  CHECK(std::isnan(bootstrap_student_factor(3)));
  std::vector<double> r{1.0, 2.0, 3.0};
  widen_replicates(r, 2.0);
  CHECK(r[0] == doctest::Approx(0.0));
  CHECK(r[1] == doctest::Approx(2.0));
  CHECK(r[2] == doctest::Approx(4.0));
}
