#include "analysis/theory_profile.hpp"

#include <cmath>
#include <utility>

#include "analysis/elastic_layer.hpp"
#include "analysis/orthotropic_layer.hpp"
#include "core/error.hpp"
#include "core/params.hpp"

namespace gsr::analysis {

TheoryProfile theory_profile(const TheoryRequest& p) {
  if (!(std::fabs(p.theta_deg) <= 90.0))
    throw Error::input("load angle out of range",
                       {.key = "--theta", .value = params::format_number(p.theta_deg), .expected = "degrees in [-90, 90]"});
  TheoryProfile out;
  out.x_over_h = p.x_over_h;
  if (out.x_over_h.empty())
    for (int k = -60; k <= 60; ++k) out.x_over_h.push_back(0.05 * k);
  std::vector<double> x;
  for (double v : out.x_over_h) x.push_back(v * p.h);
  const double theta_rad = p.theta_deg * (3.14159265358979323846 / 180.0);
  std::vector<BottomStress> s;
  if (p.model == "isotropic") {
    if (p.c11 || p.c13 || p.c33 || p.c55)
      throw Error::input("elastic constants given to the isotropic model",
                         {.key = "--model", .value = p.model,
                          .expected = "--model orthotropic with --c11 --c13 --c33 --c55, or --nu alone"});
    s = bottom_stress(ElasticLayer{p.nu, p.h}, theta_rad, 1.0, x, p.window, p.period);
  } else if (p.model == "orthotropic") {
    for (const auto& [key, value] : {std::pair{"--c11", p.c11}, {"--c13", p.c13}, {"--c33", p.c33}, {"--c55", p.c55}})
      if (!value) throw Error::input("missing option", {.key = key, .expected = "an elastic constant of the orthotropic model"});
    const OrthotropicConstants c{*p.c11, *p.c13, *p.c33, *p.c55};
    if (!is_positive_definite(c))
      throw Error::input("elastic constants not positive definite",
                         {.key = "--c11 --c13 --c33 --c55",
                          .value = params::format_number(c.c11) + " " + params::format_number(c.c13) + " " +
                                   params::format_number(c.c33) + " " + params::format_number(c.c55),
                          .expected = "C11 > 0, C33 > 0, C55 > 0 and C11 C33 > C13^2"});
    if (!(p.period > 0.0))
      throw Error::input("the orthotropic layer is periodic",
                         {.key = "--period", .value = params::format_number(p.period), .expected = "a period W > 0"});
    s = bottom_stress(OrthotropicLayer{c, p.h}, theta_rad, 1.0, x, p.window, p.period);
  } else {
    throw Error::input("unknown elastic model", {.key = "--model", .value = p.model, .expected = "isotropic or orthotropic"});
  }
  for (const BottomStress& b : s) {
    out.h_sigma_zz.push_back(p.h * b.sigma_zz);
    out.h_sigma_xz.push_back(p.h * b.sigma_xz);
  }
  return out;
}

}  // namespace gsr::analysis
