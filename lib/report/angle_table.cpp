#include "report/angle_table.hpp"

#include <cmath>

#include "core/error.hpp"

namespace gsr::report {

namespace {

const double kNaN = std::nan("");

// Index of the largest (sign +1) or smallest (sign -1) of v[begin, begin + n).
std::size_t extremum(const std::vector<double>& v, std::size_t begin, std::size_t n, double sign) {
  std::size_t best = begin;
  for (std::size_t k = begin + 1; k < begin + n; ++k)
    if (sign * v[k] > sign * v[best]) best = k;
  return best - begin;
}

Peak height(const std::vector<double>& v, const std::vector<double>& se, double sign) {
  if (v.empty()) return {kNaN, kNaN, kNaN, kNaN};
  const std::size_t k = extremum(v, 0, v.size(), sign);
  return {v[k], se.empty() ? kNaN : se[k], kNaN, kNaN};
}

}  // namespace

PeakPosition peak_position_over_samples(const std::vector<double>& x, const std::vector<double>& per_sample,
                                        double sign, const std::string& file, const std::string& key) {
  const std::size_t nx = x.size(), ns = nx == 0 ? 0 : per_sample.size() / nx;
  if (nx == 0 || ns * nx != per_sample.size())
    throw Error::input("per-sample profiles do not match the grid",
                       {.file = file, .key = key, .value = std::to_string(per_sample.size()),
                        .expected = "a multiple of " + std::to_string(nx) + " (the grid's length)"});
  if (ns == 0) return {kNaN, kNaN};
  std::vector<double> at;
  for (std::size_t s = 0; s < ns; ++s) at.push_back(x[extremum(per_sample, s * nx, nx, sign)]);
  double sum = 0.0;
  for (double v : at) sum += v;
  const double mean = sum / double(ns);
  double var = 0.0;
  for (double v : at) var += (v - mean) * (v - mean);
  return {mean, ns > 1 ? std::sqrt(var / double(ns - 1) / double(ns)) : kNaN};
}

ProfilePeaks measured_peaks(const std::vector<double>& x, const std::vector<double>& zz, const std::vector<double>& zz_se,
                            const std::vector<double>& xz, const std::vector<double>& xz_se,
                            const std::vector<double>& per_sample_zz, const std::vector<double>& per_sample_xz) {
  ProfilePeaks p{height(zz, zz_se, +1.0), height(xz, xz_se, +1.0), height(xz, xz_se, -1.0)};
  const auto set_position = [&](Peak& peak, const std::vector<double>& per_sample, double sign) {
    const PeakPosition at = peak_position_over_samples(x, per_sample, sign);
    peak.x = at.x;
    peak.x_se = at.x_se;
  };
  set_position(p.zz_max, per_sample_zz, +1.0);
  set_position(p.xz_max, per_sample_xz, +1.0);
  set_position(p.xz_min, per_sample_xz, -1.0);
  return p;
}

ProfilePeaks curve_peaks(const std::vector<double>& x, const std::vector<double>& zz, const std::vector<double>& xz) {
  ProfilePeaks p{height(zz, {}, +1.0), height(xz, {}, +1.0), height(xz, {}, -1.0)};
  const auto at = [&](const std::vector<double>& v, double sign) {
    return v.empty() || v.size() != x.size() ? kNaN : x[extremum(v, 0, v.size(), sign)];
  };
  p.zz_max.x = at(zz, +1.0);
  p.xz_max.x = at(xz, +1.0);
  p.xz_min.x = at(xz, -1.0);
  return p;
}

double superposition_residual(const std::vector<double>& plus_fx, const std::vector<double>& plus_fy,
                              const std::vector<double>& minus_fx, const std::vector<double>& minus_fy,
                              const std::vector<double>& vertical_fx, const std::vector<double>& vertical_fy,
                              double cos_theta) {
  const std::size_t n = vertical_fx.size();
  for (const auto* v : {&plus_fx, &plus_fy, &minus_fx, &minus_fy, &vertical_fy})
    if (v->size() != n)
      throw Error::input("responses of different bottom grains", {.value = std::to_string(v->size()),
                                                                  .expected = std::to_string(n) + " bottom grains"});
  double miss = 0.0, scale = 0.0;
  for (std::size_t g = 0; g < n; ++g) {
    miss = std::fmax(miss, std::fabs(plus_fx[g] + minus_fx[g] - 2.0 * cos_theta * vertical_fx[g]));
    miss = std::fmax(miss, std::fabs(plus_fy[g] + minus_fy[g] - 2.0 * cos_theta * vertical_fy[g]));
    scale = std::fmax(scale, std::fmax(std::fabs(vertical_fx[g]), std::fabs(vertical_fy[g])));
  }
  return scale > 0.0 ? miss / scale : kNaN;
}

}  // namespace gsr::report
