// The orthotropic fit (orthotropic_fit.hpp): its theory is bottom_stress's to the bit, it
// recovers the constants of noise-free synthetic profiles from an isotropic start, and it
// finds an isotropic medium isotropic.
#include "analysis/orthotropic_fit.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace gsr::analysis;

namespace {

constexpr double kDeg = 3.141592653589793238462643383279502884 / 180.0;

// Profiles at 0 and 45 degrees of the medium c on the data's grid (h = 1, W = 4.3,
// window 0.4), with a uniform error bar.
std::vector<MeasuredProfile> synthetic(const OrthotropicConstants& c) {
  std::vector<MeasuredProfile> data;
  for (const double theta : {0.0, 45.0}) {
    MeasuredProfile p;
    p.theta_deg = theta;
    p.h = 1.0;
    p.window = 0.4;
    p.period = 4.3;
    for (int k = -40; k <= 40; ++k) p.x.push_back(0.05 * k);
    const auto s = bottom_stress(OrthotropicLayer{c, p.h}, theta * kDeg, 1.0, p.x, p.window, p.period);
    for (const auto& v : s) {
      p.zz.push_back(v.sigma_zz);
      p.xz.push_back(v.sigma_xz);
    }
    p.se_zz.assign(p.x.size(), 1e-3);
    p.se_xz.assign(p.x.size(), 1e-3);
    data.push_back(p);
  }
  return data;
}

}  // namespace

TEST_CASE("Orthotropic fit: its theory is bottom_stress's, bit for bit") {
  const OrthotropicConstants c{2.0, 0.4, 1.0, 0.35};
  const auto data = synthetic(c);
  OrthotropicProfiles theory(data);
  std::vector<double> zz, xz;
  for (std::size_t k = 0; k < data.size(); ++k) {
    theory.evaluate(k, c, zz, xz);
    for (std::size_t i = 0; i < zz.size(); ++i) {
      CHECK(zz[i] == data[k].zz[i]);
      CHECK(xz[i] == data[k].xz[i]);
    }
  }
  CHECK(theory.chi_square(c).value == 0.0);
  CHECK(theory.chi_square(c).points == 2 * 2 * 81);
}

TEST_CASE("Orthotropic fit recovers the constants of noise-free profiles") {
  for (const OrthotropicConstants truth : {OrthotropicConstants{2.0, 0.4, 1.0, 0.35}, OrthotropicConstants{0.6, 0.2, 1.0, 0.5}}) {
    const auto data = synthetic(truth);
    const auto fit = fit_orthotropic(data, isotropic_constants(0.3));  // the fit divides by C33
    INFO("C11 = " << truth.c11 << ": fitted " << fit.c.c11 << " " << fit.c.c13 << " " << fit.c.c55 << ", chi2 "
                  << fit.chi2 << ", " << fit.evaluations << " evaluations");
    CHECK(fit.converged);
    CHECK(fit.chi2 < 1e-6);
    CHECK(fit.c.c11 == doctest::Approx(truth.c11).epsilon(1e-4));
    CHECK(fit.c.c13 == doctest::Approx(truth.c13).epsilon(1e-4));
    CHECK(fit.c.c55 == doctest::Approx(truth.c55).epsilon(1e-4));
    CHECK(fit.chi2_per_dof == fit.chi2 / static_cast<double>(fit.points - 3));
  }
}

TEST_CASE("Orthotropic fit of an isotropic medium is isotropic") {
  const OrthotropicConstants iso = isotropic_constants(0.25);  // C11 = C33 = 3, C13 = C55 = 1
  const auto data = synthetic(iso);
  const auto fit = fit_orthotropic(data, {1.5, 0.1, 1.0, 0.6});
  CHECK(fit.converged);
  CHECK(fit.c.c11 == doctest::Approx(1.0).epsilon(1e-4));
  CHECK(fit.c.c13 == doctest::Approx(1.0 / 3.0).epsilon(1e-4));
  CHECK(fit.c.c55 == doctest::Approx(1.0 / 3.0).epsilon(1e-4));
}
