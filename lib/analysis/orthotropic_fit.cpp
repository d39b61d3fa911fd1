#include "analysis/orthotropic_fit.hpp"

#include <sleef.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "analysis/fourier_series.hpp"
#include "core/error.hpp"

namespace gsr::analysis {
namespace {

constexpr double kDegree = fourier::kPi / 180.0;
// The fit's variables stay within |v| <= kBox: stiffness ratios between e^-6 and e^6 and
// |C13| < 0.99999 sqrt(C11 C33); beyond, chi^2 counts as infinite.
constexpr double kBox = 6.0;

using Point = std::array<double, 3>;

OrthotropicConstants from_variables(const Point& v) {
  const double c11 = Sleef_expd1_u10purec(v[0]);
  return {c11, std::sqrt(c11) * Sleef_tanhd1_u10purec(v[2]), 1.0, Sleef_expd1_u10purec(v[1])};
}

Point to_variables(const OrthotropicConstants& c) {
  const double c11 = c.c11 / c.c33, c13 = c.c13 / c.c33, c55 = c.c55 / c.c33;
  return {Sleef_logd1_u10purec(c11), Sleef_logd1_u10purec(c55), Sleef_atanhd1_u10purec(c13 / std::sqrt(c11))};
}

}  // namespace

OrthotropicProfiles::OrthotropicProfiles(const std::vector<MeasuredProfile>& data) : data_(data) {
  for (const MeasuredProfile& p : data) {
    if (!(p.h > 0.0 && p.period > 0.0 && p.window >= 0.0))
      throw Error::input("orthotropic fit: a profile needs h > 0, a period > 0 and a window >= 0");
    grids_.emplace_back(p.x, p.period);
  }
}

void OrthotropicProfiles::evaluate(std::size_t k, const OrthotropicConstants& c, std::vector<double>& zz,
                                   std::vector<double>& xz) {
  const MeasuredProfile& p = data_[k];
  const double W = p.period;
  const std::size_t nmax = fourier::mode_count(W, p.h * slowest_decay_rate(c));
  // Profiles of one preparation share h and W: their kernels are computed once per medium.
  if (!(cache_.valid && cache_.h == p.h && cache_.period == W && cache_.c.c11 == c.c11 && cache_.c.c13 == c.c13 &&
        cache_.c.c33 == c.c33 && cache_.c.c55 == c.c55 && cache_.kernels.size() == nmax)) {
    cache_ = {true, p.h, W, c, orthotropic_kernels(c, 2.0 * fourier::kPi * p.h / W, nmax)};
  }
  synthesize(k, cache_.kernels, zz, xz);
}

void OrthotropicProfiles::evaluate(std::size_t k, const LayerStack& stack, std::vector<double>& zz,
                                   std::vector<double>& xz) {
  const MeasuredProfile& p = data_[k];
  double h = 0.0;
  for (const OrthotropicLayer& layer : stack) h += layer.h;
  if (!(std::fabs(h - p.h) <= 1e-9 * p.h))
    throw Error::input("graded elasticity: the layers add up to " + std::to_string(h) + ", the profile's h is " +
                       std::to_string(p.h));
  const std::size_t nmax = fourier::mode_count(p.period, decay_length(stack));
  // As for one layer: the profiles of one preparation share the stack's kernels.
  const auto same_layer = [](const OrthotropicLayer& a, const OrthotropicLayer& b) {
    return a.h == b.h && a.c.c11 == b.c.c11 && a.c.c13 == b.c.c13 && a.c.c33 == b.c.c33 && a.c.c55 == b.c.c55;
  };
  StackKernels& cache = stack_cache_;
  if (!(cache.period == p.period && cache.kernels.size() == nmax &&
        std::equal(stack.begin(), stack.end(), cache.stack.begin(), cache.stack.end(), same_layer)))
    cache = {p.period, stack, stack_kernels(stack, p.period, nmax)};
  synthesize(k, cache.kernels, zz, xz);
}

void OrthotropicProfiles::synthesize(std::size_t k, const std::vector<BottomKernels>& kernels, std::vector<double>& zz,
                                     std::vector<double>& xz) {
  const MeasuredProfile& p = data_[k];
  const double theta = p.theta_deg * kDegree;
  const double Fz = fourier::sl_cos(theta), Fx = fourier::sl_sin(theta);
  const double W = p.period;
  // The modes as bottom_stress builds them, so the numbers are its own.
  auto modes = [&](double q) {
    const BottomKernels& kn = kernels[static_cast<std::size_t>(std::nearbyint(q * W / (2.0 * fourier::kPi))) - 1];
    fourier::Mode<2> mode;
    mode.c = {Fz * kn.zz_v, Fx * kn.xz_h};
    mode.s = {Fx * kn.zz_h, Fz * kn.xz_v};
    return mode;
  };
  grids_[k].synthesize_profile(fourier::windowed_modes<2>(modes, W, kernels.size(), p.window), Fz, Fx, zz, xz);
}

ChiSquare OrthotropicProfiles::chi_square(const OrthotropicConstants& c) {
  ChiSquare chi;
  std::vector<double> zz, xz;
  for (std::size_t k = 0; k < data_.size(); ++k) {
    evaluate(k, c, zz, xz);
    add_residuals(data_[k], zz, xz, chi);
  }
  return chi;
}

OrthotropicFit fit_orthotropic(const std::vector<MeasuredProfile>& data, const OrthotropicConstants& start) {
  check_positive_definite(start);
  OrthotropicProfiles model(data);
  OrthotropicFit fit;
  const auto chi2 = [&](const Point& v) {
    ++fit.evaluations;
    for (double e : v)
      if (!(std::fabs(e) <= kBox)) return std::numeric_limits<double>::infinity();
    return model.chi_square(from_variables(v)).value;
  };
  // Nelder-Mead (reflection 1, expansion 2, contraction 1/2, shrink 1/2), initial steps 0.2.
  std::array<Point, 4> simplex;
  std::array<double, 4> value;
  simplex[0] = to_variables(start);
  for (int d = 0; d < 3; ++d) {
    simplex[d + 1] = simplex[0];
    simplex[d + 1][d] += 0.2;
  }
  for (int k = 0; k < 4; ++k) value[k] = chi2(simplex[k]);
  constexpr std::size_t kBudget = 3000;
  while (fit.evaluations < kBudget) {
    std::array<int, 4> order{0, 1, 2, 3};
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return value[a] < value[b]; });
    const int best = order[0], worst = order[3], second = order[2];
    double size = 0.0;
    for (int k = 1; k < 4; ++k)
      for (int d = 0; d < 3; ++d) size = std::max(size, std::fabs(simplex[order[k]][d] - simplex[best][d]));
    if (size < 1e-6 && value[worst] - value[best] <= 1e-9 * (1.0 + value[best])) {
      fit.converged = true;
      break;
    }
    Point centre{0.0, 0.0, 0.0};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) centre[d] += simplex[order[k]][d] / 3.0;
    const auto along = [&](double t) {
      Point p;
      for (int d = 0; d < 3; ++d) p[d] = centre[d] + t * (simplex[worst][d] - centre[d]);
      return p;
    };
    const Point reflected = along(-1.0);
    const double fr = chi2(reflected);
    if (fr < value[best]) {
      const Point expanded = along(-2.0);
      const double fe = chi2(expanded);
      if (fe < fr) {
        simplex[worst] = expanded;
        value[worst] = fe;
      } else {
        simplex[worst] = reflected;
        value[worst] = fr;
      }
      continue;
    }
    if (fr < value[second]) {
      simplex[worst] = reflected;
      value[worst] = fr;
      continue;
    }
    const Point contracted = fr < value[worst] ? along(-0.5) : along(0.5);
    const double fc = chi2(contracted);
    if (fc < std::min(fr, value[worst])) {
      simplex[worst] = contracted;
      value[worst] = fc;
      continue;
    }
    for (int k = 1; k < 4; ++k) {  // shrink towards the best vertex
      const int v = order[k];
      for (int d = 0; d < 3; ++d) simplex[v][d] = simplex[best][d] + 0.5 * (simplex[v][d] - simplex[best][d]);
      value[v] = chi2(simplex[v]);
    }
  }
  const int best = static_cast<int>(std::min_element(value.begin(), value.end()) - value.begin());
  fit.c = from_variables(simplex[best]);
  const ChiSquare at = model.chi_square(fit.c);
  fit.chi2 = at.value;
  fit.points = at.points;
  fit.chi2_per_dof = at.points > 3 ? at.value / static_cast<double>(at.points - 3) : 0.0;
  return fit;
}

}  // namespace gsr::analysis
