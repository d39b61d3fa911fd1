#include "report/graded_table.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "analysis/orthotropic_fit.hpp"
#include "core/error.hpp"
#include "core/workflow.hpp"

namespace gsr::report {

using analysis::ChiSquare;
using analysis::LayerStack;
using analysis::MeasuredProfile;
using analysis::OrthotropicConstants;

analysis::LayerStack stack_of(const SampleBands& bands, double h) {
  const std::size_t n = bands.c.size();
  if (n == 0 || bands.lo.size() != n || bands.hi.size() != n)
    throw Error::input("graded elasticity: a stiffness profile without bands");
  LayerStack stack;
  for (std::size_t b = 0; b < n; ++b) {
    const double lo = b == 0 ? 0.0 : bands.lo[b], hi = b + 1 == n ? 1.0 : bands.hi[b];
    stack.push_back({bands.c[b], (hi - lo) * h});
  }
  return stack;
}

SampleBands mean_bands(const std::vector<SampleBands>& samples) {
  if (samples.empty()) throw Error::input("graded elasticity: no stiffness profile");
  const std::size_t n = samples.front().c.size();
  SampleBands mean{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<OrthotropicConstants>(n)};
  for (const SampleBands& s : samples) {
    if (s.c.size() != n) throw Error::input("graded elasticity: stiffness profiles of different band counts");
    for (std::size_t b = 0; b < n; ++b) {
      mean.lo[b] += s.lo[b], mean.hi[b] += s.hi[b];
      mean.c[b].c11 += s.c[b].c11, mean.c[b].c13 += s.c[b].c13, mean.c[b].c33 += s.c[b].c33, mean.c[b].c55 += s.c[b].c55;
    }
  }
  const double k = 1.0 / static_cast<double>(samples.size());
  for (std::size_t b = 0; b < n; ++b) {
    mean.lo[b] *= k, mean.hi[b] *= k;
    mean.c[b] = {mean.c[b].c11 * k, mean.c[b].c13 * k, mean.c[b].c33 * k, mean.c[b].c55 * k};
  }
  return mean;
}

namespace {

// The thickness-weighted mean of a stack's constants: one homogeneous layer.
OrthotropicConstants height_average(const LayerStack& stack) {
  OrthotropicConstants m{0, 0, 0, 0};
  double h = 0.0;
  for (const auto& layer : stack) {
    m.c11 += layer.c.c11 * layer.h, m.c13 += layer.c.c13 * layer.h;
    m.c33 += layer.c.c33 * layer.h, m.c55 += layer.c.c55 * layer.h;
    h += layer.h;
  }
  return {m.c11 / h, m.c13 / h, m.c33 / h, m.c55 / h};
}

// Chi2 of profile k against the theory (zz, xz) on its grid.
ChiSquare chi_of(const MeasuredProfile& p, const std::vector<double>& zz, const std::vector<double>& xz) {
  ChiSquare chi;
  analysis::add_residuals(p, zz, xz, chi);
  return chi;
}

std::string per_point(const ChiSquare& chi) {
  char s[32];
  std::snprintf(s, sizeof s, "%.2f", chi.value / static_cast<double>(chi.points));
  return s;
}

}  // namespace

std::string graded_table(const std::map<std::string, GradedInput>& by_preparation) {
  std::ostringstream out;
  bool header = false;
  for (const auto& [prep, input] : by_preparation) {
    if (input.profiles.empty() || input.samples.empty()) continue;
    std::vector<MeasuredProfile> data = input.profiles;
    std::sort(data.begin(), data.end(), [](const auto& a, const auto& b) { return a.theta_deg < b.theta_deg; });
    const double h = data.front().h;
    const SampleBands mean = mean_bands(input.samples);
    const LayerStack graded = stack_of(mean, h);
    const OrthotropicConstants homogeneous = height_average(graded);
    const analysis::OrthotropicFit fit = analysis::fit_orthotropic(data, homogeneous);
    if (!header) {
      out << "\nGraded elasticity: the stiffness profile as a stack of orthotropic layers (one per band, the "
             "lowest and the highest extended to the bottom and the top, C13 the mean of C13 and C31), "
             "nothing fitted, against the measured profiles; chi2 per point (both components, each point "
             "weighted by its standard error over samples).\n";
      header = true;
    }
    out << "\n" << prep << ", the stack of the bands' means over " << input.samples.size()
        << " samples (layer 1 the lowest; constants in units of P):\n\n"
           "| layer | height / h | C33 / P | C11/C33 | C13/C33 | C55/C33 |\n|---|---|---|---|---|---|\n";
    double below = 0.0;
    for (std::size_t b = 0; b < graded.size(); ++b) {
      const auto& c = graded[b].c;
      char row[200];
      std::snprintf(row, sizeof row, "| %zu | %.2f-%.2f | %.1f | %.3f | %.3f | %.3f |\n", b + 1, below / h,
                    (below + graded[b].h) / h, c.c33, c.c11 / c.c33, c.c13 / c.c33, c.c55 / c.c33);
      out << row;
      below += graded[b].h;
    }
    {
      char row[200];
      std::snprintf(row, sizeof row, "| height average | 0.00-1.00 | %.1f | %.3f | %.3f | %.3f |\n", homogeneous.c33,
                    homogeneous.c11 / homogeneous.c33, homogeneous.c13 / homogeneous.c33,
                    homogeneous.c55 / homogeneous.c33);
      out << row;
    }
    // Each sample's own stack (those whose every band is positive definite).
    std::vector<LayerStack> own;
    for (const SampleBands& s : input.samples)
      if (std::all_of(s.c.begin(), s.c.end(), analysis::is_positive_definite)) own.push_back(stack_of(s, h));
    out << "\n| direction | points | homogeneous, fitted | homogeneous, height average | graded, mean bands | "
           "graded, each sample (" << own.size() << " of " << input.samples.size() << ") |\n|---|---|---|---|---|---|\n";
    analysis::OrthotropicProfiles theory(data);
    ChiSquare all[4];
    std::vector<double> zz, xz;
    for (std::size_t d = 0; d < data.size(); ++d) {
      ChiSquare chi[4];
      theory.evaluate(d, fit.c, zz, xz);
      chi[0] = chi_of(data[d], zz, xz);
      theory.evaluate(d, homogeneous, zz, xz);
      chi[1] = chi_of(data[d], zz, xz);
      theory.evaluate(d, graded, zz, xz);
      chi[2] = chi_of(data[d], zz, xz);
      std::vector<double> mean_zz(data[d].x.size(), 0.0), mean_xz(data[d].x.size(), 0.0);
      for (const LayerStack& stack : own) {
        theory.evaluate(d, stack, zz, xz);
        for (std::size_t i = 0; i < zz.size(); ++i) mean_zz[i] += zz[i] / own.size(), mean_xz[i] += xz[i] / own.size();
      }
      if (!own.empty()) chi[3] = chi_of(data[d], mean_zz, mean_xz);
      out << "| " << direction_tag(data[d].theta_deg) << " | " << chi[0].points;
      for (int m = 0; m < 4; ++m) {
        out << " | " << (m == 3 && own.empty() ? "-" : per_point(chi[m]));
        all[m].value += chi[m].value, all[m].points += chi[m].points;
      }
      out << " |\n";
    }
    out << "| all | " << all[0].points;
    for (int m = 0; m < 4; ++m) out << " | " << (m == 3 && own.empty() ? "-" : per_point(all[m]));
    out << " |\n";
  }
  return out.str();
}

}  // namespace gsr::report
