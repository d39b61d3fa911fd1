// The graded-elasticity table (report/graded_table.hpp) on profiles made by a known stack of
// layers: its own stack predicts them to round-off, the homogeneous layer of the stack's
// height-averaged constants does not, a sample whose band is not positive definite is left
// out of the per-sample prediction and counted, the jackknife sees the samples, and
// stiffness profiles of other samples are refused.
#include "report/graded_table.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "core/error.hpp"

using namespace gsr::analysis;
using gsr::report::GradedInput;
using gsr::report::SampleBands;

namespace {

constexpr double kDeg = 3.141592653589793238462643383279502884 / 180.0;

// A soft, horizontally stiff top (the upper quarter) on a stiffer bulk, in three bands.
SampleBands known_bands(std::int64_t sample) {
  return {sample, {0.10, 0.40, 0.75}, {0.40, 0.75, 0.90},
          {{500, 180, 540, 200}, {480, 170, 520, 190}, {300, 120, 160, 90}}};
}

// Profiles of four samples 1 .. 4 whose rows lie 1e-3 above and below the stack's theory
// by turns (mean: the theory; standard error over samples: 1e-3 / sqrt(3)).
std::vector<SampledProfile> profiles_of(const LayerStack& stack) {
  std::vector<SampledProfile> data;
  for (const double theta : {45.0, 0.0}) {  // out of order: the table sorts them
    MeasuredProfile p;
    p.theta_deg = theta, p.h = 2.0, p.window = 0.8, p.period = 8.6;
    for (int k = -40; k <= 40; ++k) p.x.push_back(0.1 * k);
    for (const auto& v : bottom_stress(stack, theta * kDeg, 1.0, p.x, p.window, p.period)) {
      p.zz.push_back(v.sigma_zz);
      p.xz.push_back(v.sigma_xz);
    }
    p.se_zz.assign(p.x.size(), 1e-3 / std::sqrt(3.0));
    p.se_xz.assign(p.x.size(), 1e-3 / std::sqrt(3.0));
    SampledProfile sp{p, {}, {}, {}, {}};
    for (std::int64_t n = 1; n <= 4; ++n) {
      const double d = n % 2 ? 1e-3 : -1e-3;
      std::vector<double> zz = p.zz, xz = p.xz;
      for (auto& v : zz) v += d;
      for (auto& v : xz) v += d;
      sp.sample_zz.push_back(zz), sp.sample_xz.push_back(xz);
      sp.sample_weight.push_back(1.0), sp.sample_number.push_back(n);
    }
    data.push_back(sp);
  }
  return data;
}

// The cells of the table's "| all |" row: "all", the points, then chi2 / point of the four media.
std::vector<std::string> all_row(const std::string& table) {
  std::istringstream in(table.substr(table.find("| all |")));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> cells;
  std::istringstream row(line);
  std::string cell;
  while (std::getline(row, cell, '|'))
    if (cell.size() > 1) cells.push_back(cell.substr(1, cell.size() - 2));
  return cells;
}

}  // namespace

TEST_CASE("Graded table: the stack of a stiffness profile spans the layer") {
  const LayerStack stack = gsr::report::stack_of(known_bands(1), 2.0);
  REQUIRE(stack.size() == 3);
  CHECK(stack[0].h == doctest::Approx(0.8));  // 0 .. 0.40: the clamp's layer joins band 1
  CHECK(stack[1].h == doctest::Approx(0.7));
  CHECK(stack[2].h == doctest::Approx(0.5));  // 0.75 .. 1
  CHECK(stack[2].c.c33 == 160);
  SampleBands other = known_bands(2);
  other.hi[0] = 0.44, other.lo[1] = 0.44;
  other.c[2].c33 = 200;
  const SampleBands mean = gsr::report::mean_bands({known_bands(1), other});
  CHECK(mean.hi[0] == doctest::Approx(0.42));
  CHECK(mean.c[2].c33 == doctest::Approx(180));
  CHECK(mean.c[0].c11 == doctest::Approx(500));
}

TEST_CASE("Graded table: the known stack predicts its own profiles, a homogeneous layer does not") {
  GradedInput input;
  input.samples = {known_bands(1), known_bands(2), known_bands(4)};
  SampleBands broken = known_bands(3);
  broken.c[1].c13 = 800;  // C13^2 > C11 C33 (the mean of the four still positive definite)
  input.samples.push_back(broken);
  // The mean of the four samples is not the known stack: give the profiles of that mean.
  input.profiles = profiles_of(gsr::report::stack_of(gsr::report::mean_bands(input.samples), 2.0));
  const std::string table = gsr::report::graded_table({{"grain-by-grain", input}});
  INFO(table);
  const auto all = all_row(table);
  REQUIRE(all.size() == 6);
  CHECK(all[0] == "all");
  CHECK(all[1] == "324");  // 2 directions x 81 points x 2 components
  CHECK(all[4].substr(0, 8) == "0.00 +- ");  // graded, mean bands: its own profiles
  CHECK(std::stod(all[4].substr(8)) > 0.0);  // leaving a sample out moves the mean bands
  CHECK(std::stod(all[3]) > 100.0);  // the height-averaged homogeneous layer: far off
  CHECK(std::stod(all[2]) < std::stod(all[3]));  // a fit does better than the average
  CHECK(table.find("graded, each sample (3 of 4)") != std::string::npos);
  CHECK(std::stod(all[5]) > 1.0);  // the three good samples' own stack is another medium
  // The broken sample moves the mean bands: the jackknife leaves the difference undecided.
  CHECK(table.find("errors: undecided |") != std::string::npos);
}

TEST_CASE("Graded table: four samples of one stack decide against the homogeneous layer") {
  GradedInput input;
  for (std::int64_t n = 1; n <= 4; ++n) input.samples.push_back(known_bands(n));
  input.profiles = profiles_of(gsr::report::stack_of(known_bands(1), 2.0));
  const std::string table = gsr::report::graded_table({{"grain-by-grain", input}});
  INFO(table);
  // Leaving a sample out keeps the stack (every sample has it): graded stays at 0 while the
  // height average stays far off, so the difference is decided.
  CHECK(table.find("| graded, mean bands - homogeneous, height average | -") != std::string::npos);
  CHECK(table.find("errors: graded lower |") != std::string::npos);
}

TEST_CASE("Graded table: stiffness profiles of other samples than the profiles' are refused") {
  GradedInput input;
  input.samples = {known_bands(1), known_bands(2), known_bands(3), known_bands(5)};
  input.profiles = profiles_of(gsr::report::stack_of(known_bands(1), 2.0));
  CHECK_THROWS_AS(gsr::report::graded_table({{"rain-like", input}}), gsr::Error);
}
