// Checks of the stacked orthotropic layers (graded elasticity, docs/elastic-theory.md
// section 13): a stack of one layer and a layer cut into identical sublayers are the single
// layer; a common scale of all constants changes nothing; force and torque balance and the
// clamped-bottom moment of a stack; refused input. An independent finite-element solution of
// two very different layers is test_orthotropic_fe.cpp.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "analysis/orthotropic_layer.hpp"
#include "core/error.hpp"
#include "stress_difference.hpp"

using namespace gsr::analysis;

namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;
constexpr double kDeg = kPi / 180.0;
constexpr OrthotropicConstants kStiffX{4.0, 0.6, 1.0, 0.25};
constexpr OrthotropicConstants kStiffZ{1.0, 0.3, 2.5, 0.8};

std::vector<double> grid() {
  std::vector<double> x;
  for (int k = -40; k <= 40; ++k) x.push_back(0.05 * k);
  return x;
}

}  // namespace

TEST_CASE("Layer stack: one layer, or one layer cut in three, is the single layer") {
  const auto x = grid();
  for (const OrthotropicConstants c : {kStiffX, kStiffZ})
    for (const double theta : {0.0, 45.0, -75.0}) {
      const auto single = bottom_stress(OrthotropicLayer{c, 1.0}, theta * kDeg, 1.0, x, 0.4, 4.3);
      const auto one = bottom_stress(LayerStack{{c, 1.0}}, theta * kDeg, 1.0, x, 0.4, 4.3);
      const auto cut = bottom_stress(LayerStack{{c, 0.25}, {c, 0.45}, {c, 0.3}}, theta * kDeg, 1.0, x, 0.4, 4.3);
      INFO("C11 = " << c.c11 << ", theta = " << theta);
      // Round-off of different step sizes through the layer: observed <= 2.4e-15.
      CHECK(max_diff(one, single) < 1e-12);
      CHECK(max_diff(cut, single) < 1e-12);
    }
}

TEST_CASE("Layer stack: only the ratios of all the constants enter") {
  const auto x = grid();
  const LayerStack a{{kStiffZ, 0.6}, {{0.3 * kStiffX.c11, 0.3 * kStiffX.c13, 0.3, 0.3 * kStiffX.c55}, 0.4}};
  LayerStack b = a;
  for (auto& layer : b) layer.c = {7 * layer.c.c11, 7 * layer.c.c13, 7 * layer.c.c33, 7 * layer.c.c55};
  const double d = max_diff(bottom_stress(a, 0.3, 1.0, x, 0.4, 4.3), bottom_stress(b, 0.3, 1.0, x, 0.4, 4.3));
  CHECK(d < 1e-13);
  // ... while the ratio between the layers does: the soft top three times softer again.
  LayerStack c = a;
  c[1].c = {c[1].c.c11 / 3, c[1].c.c13 / 3, c[1].c.c33 / 3, c[1].c.c55 / 3};
  CHECK(max_diff(bottom_stress(a, 0.3, 1.0, x, 0.4, 4.3), bottom_stress(c, 0.3, 1.0, x, 0.4, 4.3)) > 1e-3);
}

TEST_CASE("Layer stack: force balance, torque balance and the clamped-bottom moment") {
  // Over one period: int S_zz = F_z, int S_xz = F_x, int x S_zz = h F_x (torque about the
  // load point, any medium). The clamp and the periodicity leave every depth without mean
  // horizontal strain, so there sigma_xx averages to (C13 / C33) sigma_zz of its layer, and
  // int x S_xz = F_z sum over layers of (C13 / C33) h_k.
  const LayerStack stack{{kStiffZ, 0.5}, {kStiffX, 0.2}, {{0.5, 0.1, 0.4, 0.3}, 0.3}};
  double lever = 0.0, decay = 0.0;
  for (const auto& layer : stack) {
    lever += layer.c.c13 / layer.c.c33 * layer.h;
    decay += layer.h * slowest_decay_rate(layer.c);
  }
  CHECK(decay_length(stack) == doctest::Approx(decay).epsilon(1e-15));
  const double W = 60.0 / (decay / 1.0);  // exp(-W / (2 L)) ~ 1e-13 at the cell's edge
  constexpr int kPoints = 6000;
  std::vector<double> x;
  for (int k = 0; k < kPoints; ++k) x.push_back(-0.5 * W + (k + 0.5) * W / kPoints);
  for (const double theta : {0.0, 45.0, 90.0}) {
    const double Fz = std::cos(theta * kDeg), Fx = std::sin(theta * kDeg);
    const auto s = bottom_stress(stack, theta * kDeg, 1.0, x, 0.0, W);
    double zz0 = 0, xz0 = 0, zz1 = 0, xz1 = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      const double dx = W / kPoints;
      zz0 += s[k].sigma_zz * dx, xz0 += s[k].sigma_xz * dx;
      zz1 += x[k] * s[k].sigma_zz * dx, xz1 += x[k] * s[k].sigma_xz * dx;
    }
    INFO("theta = " << theta);
    CHECK(zz0 == doctest::Approx(Fz).epsilon(1e-9).scale(1.0));
    CHECK(xz0 == doctest::Approx(Fx).epsilon(1e-9).scale(1.0));
    CHECK(std::fabs(zz1 - 1.0 * Fx) < 1e-6);
    CHECK(std::fabs(xz1 - lever * Fz) < 1e-6);
  }
}

TEST_CASE("Layer stack: refused input") {
  const std::vector<double> x{0.0};
  CHECK_THROWS_AS(bottom_stress(LayerStack{}, 0.0, 1.0, x, 0.0, 4.0), gsr::Error);
  CHECK_THROWS_AS(bottom_stress(LayerStack{{kStiffX, 0.5}, {kStiffZ, 0.0}}, 0.0, 1.0, x, 0.0, 4.0), gsr::Error);
  CHECK_THROWS_AS(bottom_stress(LayerStack{{kStiffX, 0.5}, {kStiffZ, NAN}}, 0.0, 1.0, x, 0.0, 4.0), gsr::Error);
  CHECK_THROWS_AS(bottom_stress(LayerStack{{kStiffX, 0.5}, {{1.0, 2.0, 1.0, 1.0}, 0.5}}, 0.0, 1.0, x, 0.0, 4.0),
                  gsr::Error);
  CHECK_THROWS_AS(bottom_stress(LayerStack{{kStiffX, 1.0}}, 0.0, 1.0, x, 0.0, 0.0), gsr::Error);
}
