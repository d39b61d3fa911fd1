// The graded-elasticity table (report/graded_table.hpp) on profiles made by a known stack of
// layers: its own stack predicts them to round-off, the homogeneous layer of the stack's
// height-averaged constants does not, and a sample whose band is not positive definite is
// left out of the per-sample prediction and counted.
#include "report/graded_table.hpp"

#include <doctest/doctest.h>

#include <sstream>
#include <string>

using namespace gsr::analysis;
using gsr::report::GradedInput;
using gsr::report::SampleBands;

namespace {

constexpr double kDeg = 3.141592653589793238462643383279502884 / 180.0;

// A soft, horizontally stiff top (the upper quarter) on a stiffer bulk, in three bands.
SampleBands known_bands() {
  return {{0.10, 0.40, 0.75}, {0.40, 0.75, 0.90},
          {{500, 180, 540, 200}, {480, 170, 520, 190}, {300, 120, 160, 90}}};
}

std::vector<MeasuredProfile> profiles_of(const LayerStack& stack) {
  std::vector<MeasuredProfile> data;
  for (const double theta : {45.0, 0.0}) {  // out of order: the table sorts them
    MeasuredProfile p;
    p.theta_deg = theta, p.h = 2.0, p.window = 0.8, p.period = 8.6;
    for (int k = -40; k <= 40; ++k) p.x.push_back(0.1 * k);
    for (const auto& v : bottom_stress(stack, theta * kDeg, 1.0, p.x, p.window, p.period)) {
      p.zz.push_back(v.sigma_zz);
      p.xz.push_back(v.sigma_xz);
    }
    p.se_zz.assign(p.x.size(), 1e-3);
    p.se_xz.assign(p.x.size(), 1e-3);
    data.push_back(p);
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
  const LayerStack stack = gsr::report::stack_of(known_bands(), 2.0);
  REQUIRE(stack.size() == 3);
  CHECK(stack[0].h == doctest::Approx(0.8));  // 0 .. 0.40: the clamp's layer joins band 1
  CHECK(stack[1].h == doctest::Approx(0.7));
  CHECK(stack[2].h == doctest::Approx(0.5));  // 0.75 .. 1
  CHECK(stack[2].c.c33 == 160);
  SampleBands other = known_bands();
  other.hi[0] = 0.44, other.lo[1] = 0.44;
  other.c[2].c33 = 200;
  const SampleBands mean = gsr::report::mean_bands({known_bands(), other});
  CHECK(mean.hi[0] == doctest::Approx(0.42));
  CHECK(mean.c[2].c33 == doctest::Approx(180));
  CHECK(mean.c[0].c11 == doctest::Approx(500));
}

TEST_CASE("Graded table: the known stack predicts its own profiles, a homogeneous layer does not") {
  GradedInput input;
  input.samples = {known_bands(), known_bands()};
  SampleBands broken = known_bands();
  broken.c[1].c13 = 800;  // C13^2 > C11 C33 (the mean of the three still positive definite)
  input.samples.push_back(broken);
  // The mean of the three samples is not the known stack: give the profiles of that mean.
  input.profiles = profiles_of(gsr::report::stack_of(gsr::report::mean_bands(input.samples), 2.0));
  const std::string table = gsr::report::graded_table({{"grain-by-grain", input}});
  INFO(table);
  const auto all = all_row(table);
  REQUIRE(all.size() == 6);
  CHECK(all[0] == "all");
  CHECK(all[1] == "324");  // 2 directions x 81 points x 2 components
  CHECK(std::stod(all[4]) == 0.0);   // graded, mean bands: its own profiles ("0.00")
  CHECK(std::stod(all[3]) > 100.0);  // the height-averaged homogeneous layer: far off
  CHECK(std::stod(all[2]) < std::stod(all[3]));  // a fit does better than the average
  CHECK(table.find("graded, each sample (2 of 3)") != std::string::npos);
  CHECK(std::stod(all[5]) > 1.0);  // the two good samples' own stack is another medium
}
