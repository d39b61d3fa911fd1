#include "analysis/profile_peaks.hpp"

#include <cmath>
#include <cstddef>

#include "analysis/orthotropic_fit.hpp"

namespace gsr::analysis {

namespace {

struct Extremum {
  double height, x;
};

// The largest of v, refined by the parabola through it and its neighbours (none at an end
// of the grid, nor where the three points do not bend downwards).
Extremum largest(const std::vector<double>& x, const std::vector<double>& v) {
  std::size_t k = 0;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i] > v[k]) k = i;
  if (k == 0 || k + 1 >= v.size()) return {v[k], x[k]};
  const double a = v[k - 1], b = v[k], c = v[k + 1];
  const double bend = a - 2.0 * b + c;
  const double step = 0.5 * (x[k + 1] - x[k - 1]);
  if (!(bend < 0.0)) return {b, x[k]};
  const double t = 0.5 * (a - c) / bend;  // vertex at x_k + t step, |t| <= 1/2
  return {b - 0.25 * (a - c) * t, x[k] + t * step};
}

}  // namespace

Peaks curve_peaks(const std::vector<double>& x, const std::vector<double>& zz, const std::vector<double>& xz,
                  double h) {
  Peaks p;
  std::vector<double> abs_xz(xz.size());
  for (std::size_t i = 0; i < xz.size(); ++i) abs_xz[i] = std::fabs(xz[i]);
  const Extremum s = largest(x, abs_xz), n = largest(x, zz);
  p.xz_height = s.height * h;
  p.xz_x = s.x / h;
  p.zz_height = n.height * h;
  p.zz_x = n.x / h;
  return p;
}

Peaks raw_peaks(const MeasuredProfile& p) {
  const std::size_t g = p.x.size();
  bool mirrored = p.theta_deg == 0.0;
  for (std::size_t i = 0; mirrored && i < g; ++i) mirrored = p.x[i] == -p.x[g - 1 - i];
  if (!mirrored) return curve_peaks(p.x, p.zz, p.xz, p.h);
  // The vertical load: sigma_zz even, sigma_xz odd in x. The odd part's maximum is taken
  // on x > 0 (its mirror image is the minimum).
  std::vector<double> zz(g), xz(g);
  for (std::size_t i = 0; i < g; ++i) {
    zz[i] = 0.5 * (p.zz[i] + p.zz[g - 1 - i]);
    xz[i] = 0.5 * (p.xz[i] - p.xz[g - 1 - i]);
  }
  std::vector<double> x_pos, xz_pos;
  for (std::size_t i = 0; i < g; ++i)
    if (p.x[i] >= 0.0) {
      x_pos.push_back(p.x[i]);
      xz_pos.push_back(xz[i]);
    }
  Peaks out = curve_peaks(p.x, zz, xz, p.h);
  const double sign = [&] {  // the lobe on x > 0 with the larger |value|
    double largest = 0.0;
    for (double v : xz_pos)
      if (std::fabs(v) > std::fabs(largest)) largest = v;
    return largest < 0.0 ? -1.0 : 1.0;
  }();
  for (double& v : xz_pos) v *= sign;
  const Extremum s = largest(x_pos, xz_pos);
  out.xz_height = s.height * p.h;
  out.xz_x = s.x / p.h;
  return out;
}

Peaks orthotropic_curve_peaks(const MeasuredProfile& p, const OrthotropicConstants& c) {
  // A fine grid symmetric about 0 (so that the vertical load's curve is symmetrised as the
  // raw estimator's profile is) within the profile's x range.
  MeasuredProfile fine = p;
  fine.x.clear();
  const double step = p.h / 200.0, reach = std::fmin(-p.x.front(), p.x.back());
  const auto n = static_cast<long>(std::floor(reach / step));
  for (long i = -n; i <= n; ++i) fine.x.push_back(step * static_cast<double>(i));
  fine.se_zz.assign(fine.x.size(), 0.0);
  fine.se_xz.assign(fine.x.size(), 0.0);
  const std::vector<MeasuredProfile> one{fine};
  OrthotropicProfiles theory(one);
  theory.evaluate(0, c, fine.zz, fine.xz);
  return raw_peaks(fine);
}

}  // namespace gsr::analysis
