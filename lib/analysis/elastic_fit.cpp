#include "analysis/elastic_fit.hpp"

#include <cmath>
#include <limits>

#include "analysis/elastic_layer.hpp"
#include "analysis/fourier_series.hpp"
#include "core/error.hpp"

namespace gsr::analysis {

void theory_profile(const MeasuredProfile& p, double nu, std::vector<double>& zz, std::vector<double>& xz) {
  const double theta = p.theta_deg * (3.14159265358979323846 / 180.0);
  const std::vector<BottomStress> s = bottom_stress({nu, p.h}, theta, 1.0, p.x, p.window, p.period);
  zz.resize(s.size());
  xz.resize(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    zz[k] = s[k].sigma_zz;
    xz[k] = s[k].sigma_xz;
  }
}

namespace {

// The isotropic theory of a set of periodic profiles for many nu in a row (a fit): each
// grid's trigonometric table is computed once; the numbers are bottom_stress's.
class IsotropicProfiles {
 public:
  explicit IsotropicProfiles(const std::vector<MeasuredProfile>& data) : data_(data) {
    for (const MeasuredProfile& p : data) grids_.emplace_back(p.x, p.period);
  }
  void evaluate(std::size_t k, double nu, std::vector<double>& zz, std::vector<double>& xz) {
    const MeasuredProfile& p = data_[k];
    if (!(p.period > 0.0 && std::isfinite(p.period))) {  // not periodic: the general path
      theory_profile(p, nu, zz, xz);
      return;
    }
    const double theta = p.theta_deg * (3.14159265358979323846 / 180.0);
    const double Fz = 1.0 * fourier::sl_cos(theta), Fx = 1.0 * fourier::sl_sin(theta);
    const double h = p.h;
    const std::size_t nmax = fourier::mode_count(p.period, h);
    auto modes = [nu, h, Fz, Fx](double q) {
      const BottomKernels kn = bottom_kernels(nu, q * h);
      fourier::Mode<2> m;
      m.c = {Fz * kn.zz_v, Fx * kn.xz_h};
      m.s = {Fx * kn.zz_h, Fz * kn.xz_v};
      return m;
    };
    grids_[k].synthesize_profile(fourier::windowed_modes<2>(modes, p.period, nmax, p.window), Fz, Fx, zz, xz);
  }
  ChiSquare chi_square(double nu);

 private:
  const std::vector<MeasuredProfile>& data_;
  std::vector<fourier::PeriodicGrid> grids_;
};

ChiSquare IsotropicProfiles::chi_square(double nu) {
  ChiSquare c;
  std::vector<double> zz, xz;
  for (std::size_t j = 0; j < data_.size(); ++j) {
    const MeasuredProfile& p = data_[j];
    evaluate(j, nu, zz, xz);
    add_residuals(p, zz, xz, c);
  }
  return c;
}

}  // namespace

void add_residuals(const MeasuredProfile& p, const std::vector<double>& zz, const std::vector<double>& xz,
                   ChiSquare& chi) {
  for (std::size_t k = 0; k < p.x.size(); ++k) {
    if (p.se_zz[k] > 0.0) {
      const double r = (p.zz[k] - zz[k]) / p.se_zz[k];
      chi.value += r * r;
      ++chi.points;
    }
    if (p.se_xz[k] > 0.0) {
      const double r = (p.xz[k] - xz[k]) / p.se_xz[k];
      chi.value += r * r;
      ++chi.points;
    }
  }
}

ChiSquare chi_square(const std::vector<MeasuredProfile>& data, double nu) { return IsotropicProfiles(data).chi_square(nu); }

NuFit fit_nu(const std::vector<MeasuredProfile>& data, double nu_min, double nu_max) {
  if (!(nu_min < nu_max) || nu_min <= -1.0 || nu_max > 0.5)
    throw Error::input("bad fit interval for nu", {.key = "elastic_fit.nu_min, nu_max",
                                                  .expected = "-1 < nu_min < nu_max <= 0.5"});
  NuFit f;
  IsotropicProfiles model(data);
  auto chi2 = [&](double nu) { return model.chi_square(nu).value; };
  const auto steps = static_cast<int>(std::ceil((nu_max - nu_min) / 0.01 - 1e-9));
  std::size_t best = 0;
  for (int k = 0; k <= steps; ++k) {
    const double nu = std::min(nu_max, nu_min + 0.01 * k);
    f.scan_nu.push_back(nu);
    f.scan_chi2.push_back(chi2(nu));
    if (f.scan_chi2.back() < f.scan_chi2[best]) best = f.scan_nu.size() - 1;
  }
  // Golden section on the bracket around the best scan point.
  double a = f.scan_nu[best > 0 ? best - 1 : 0], b = f.scan_nu[std::min(best + 1, f.scan_nu.size() - 1)];
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a), fc = chi2(c), fd = chi2(d);
  while (b - a > 1e-7) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = chi2(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = chi2(d);
    }
  }
  f.nu = 0.5 * (a + b);
  const ChiSquare at = model.chi_square(f.nu);
  f.chi2 = at.value;
  f.points = at.points;
  f.chi2_per_dof = at.points > 1 ? at.value / static_cast<double>(at.points - 1) : 0.0;
  f.at_bound = f.nu - nu_min < 1e-4 || nu_max - f.nu < 1e-4;
  const double step = 0.005;
  const double lo = std::max(nu_min, f.nu - step), hi = std::min(nu_max, f.nu + step);
  const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  const double curvature = (chi2(hi) - 2.0 * chi2(mid) + chi2(lo)) / (half * half);
  f.se_curvature = curvature > 0.0 ? std::sqrt(2.0 / curvature) : std::numeric_limits<double>::infinity();
  return f;
}

}  // namespace gsr::analysis
