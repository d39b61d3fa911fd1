#include "analysis/profile_peaks.hpp"

#include <cmath>
#include <cstddef>

#include "analysis/orthotropic_fit.hpp"

namespace gsr::analysis {

namespace {

struct Extremum {
  double height, x;
};

// The vertex of the least-squares parabola through the points of v within `reach` of grid
// point k (at least three), kept inside those points, and the parabola's value there; the
// point itself where the fit does not bend downwards. Offsets are taken from x[k] so that
// the normal equations stay well scaled.
Extremum windowed_vertex(const std::vector<double>& x, const std::vector<double>& v, std::size_t k, double reach) {
  std::size_t lo = k, hi = k;
  while (lo > 0 && x[k] - x[lo - 1] <= reach) --lo;  // reach lies between grid points
  while (hi + 1 < v.size() && x[hi + 1] - x[k] <= reach) ++hi;
  if (hi - lo < 2) return {v[k], x[k]};
  // Normal equations of v ~ a u^2 + b u + c, u = x - x[k].
  double m[3][4] = {};
  for (std::size_t i = lo; i <= hi; ++i) {
    const double u = x[i] - x[k], row[3] = {u * u, u, 1.0};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m[r][c] += row[r] * row[c];
      m[r][3] += row[r] * v[i];
    }
  }
  for (int c = 0; c < 3; ++c)  // Gaussian elimination: the matrix is symmetric positive definite
    for (int r = c + 1; r < 3; ++r) {
      const double f = m[r][c] / m[c][c];
      for (int j = c; j < 4; ++j) m[r][j] -= f * m[c][j];
    }
  const double c0 = m[2][3] / m[2][2];
  const double b = (m[1][3] - m[1][2] * c0) / m[1][1];
  const double a = (m[0][3] - m[0][2] * c0 - m[0][1] * b) / m[0][0];
  if (!(a < 0.0)) return {v[k], x[k]};
  const double u = std::fmin(std::fmax(-b / (2.0 * a), x[lo] - x[k]), x[hi] - x[k]);
  return {(a * u + b) * u + c0, x[k] + u};
}

// The largest of v: with reach > 0 the vertex of the least-squares parabola over the points
// within reach of the highest one (windowed_vertex); with reach 0 the highest point refined
// by the parabola through it and its neighbours (none at an end of the grid, nor where the
// three points do not bend downwards).
Extremum largest(const std::vector<double>& x, const std::vector<double>& v, double reach) {
  std::size_t k = 0;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i] > v[k]) k = i;
  if (reach > 0.0) return windowed_vertex(x, v, k, reach);
  if (k == 0 || k + 1 >= v.size()) return {v[k], x[k]};
  const double a = v[k - 1], b = v[k], c = v[k + 1];
  const double bend = a - 2.0 * b + c;
  if (!(bend < 0.0)) return {b, x[k]};
  const double t = 0.5 * (a - c) / bend;  // vertex at x_k + t step, |t| <= 1/2
  return {b - 0.25 * (a - c) * t, x[k] + t * 0.5 * (x[k + 1] - x[k - 1])};
}

}  // namespace

Peaks curve_peaks(const std::vector<double>& x, const std::vector<double>& zz, const std::vector<double>& xz,
                  double h, double reach) {
  Peaks p;
  std::vector<double> abs_xz(xz.size());
  for (std::size_t i = 0; i < xz.size(); ++i) abs_xz[i] = std::fabs(xz[i]);
  const Extremum s = largest(x, abs_xz, reach), n = largest(x, zz, reach);
  p.xz_height = s.height * h;
  p.xz_x = s.x / h;
  p.zz_height = n.height * h;
  p.zz_x = n.x / h;
  return p;
}

namespace {

// The peaks of a profile on its grid, by windowed_vertex within reach (0: the three-point
// parabola).
Peaks profile_peaks(const MeasuredProfile& p, double reach) {
  const std::size_t g = p.x.size();
  bool mirrored = p.theta_deg == 0.0;
  for (std::size_t i = 0; mirrored && i < g; ++i) mirrored = p.x[i] == -p.x[g - 1 - i];
  if (!mirrored) return curve_peaks(p.x, p.zz, p.xz, p.h, reach);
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
  Peaks out = curve_peaks(p.x, zz, xz, p.h, reach);
  // The even sigma_zz peaks on the axis by symmetry: its position is not estimated (the
  // noise of a flat top would only move it about 0); its height is the windowed maximum.
  out.zz_x = 0.0;
  const double sign = [&] {  // the lobe on x > 0 with the larger |value|
    double largest = 0.0;
    for (double v : xz_pos)
      if (std::fabs(v) > std::fabs(largest)) largest = v;
    return largest < 0.0 ? -1.0 : 1.0;
  }();
  for (double& v : xz_pos) v *= sign;
  const Extremum s = largest(x_pos, xz_pos, reach);
  out.xz_height = s.height * p.h;
  out.xz_x = s.x / p.h;
  return out;
}

}  // namespace

Peaks raw_peaks(const MeasuredProfile& p) { return profile_peaks(p, kRawPeakReach * p.h); }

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
  return profile_peaks(fine, 0.0);
}

}  // namespace gsr::analysis
