#include "report/graded_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "analysis/orthotropic_fit.hpp"
#include "analysis/uncertainty.hpp"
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
  SampleBands mean{0, std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<OrthotropicConstants>(n)};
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

// The four media's chi2 on profiles (sorted by direction) with the stiffness profiles of
// the same samples: fitted homogeneous, height-averaged homogeneous, the mean bands' stack,
// each sample's own stack (the mean of their predictions).
constexpr int kMedia = 4;
struct MediaChi {
  std::vector<std::array<ChiSquare, kMedia>> by_direction;
  std::array<ChiSquare, kMedia> all{};
  std::size_t own = 0;  // samples whose every band is positive definite
  LayerStack graded;
  OrthotropicConstants homogeneous{};
};

MediaChi media_chi(const std::vector<MeasuredProfile>& data, const std::vector<SampleBands>& samples) {
  MediaChi r;
  const double h = data.front().h;
  r.graded = stack_of(mean_bands(samples), h);
  r.homogeneous = height_average(r.graded);
  const analysis::OrthotropicFit fit = analysis::fit_orthotropic(data, r.homogeneous);
  std::vector<LayerStack> own;
  for (const SampleBands& s : samples)
    if (std::all_of(s.c.begin(), s.c.end(), analysis::is_positive_definite)) own.push_back(stack_of(s, h));
  r.own = own.size();
  analysis::OrthotropicProfiles theory(data);
  std::vector<double> zz, xz;
  for (std::size_t d = 0; d < data.size(); ++d) {
    std::array<ChiSquare, kMedia> chi{};
    const auto add = [&](int m, const std::vector<double>& a, const std::vector<double>& b) {
      analysis::add_residuals(data[d], a, b, chi[m]);
      r.all[m].value += chi[m].value, r.all[m].points += chi[m].points;
    };
    theory.evaluate(d, fit.c, zz, xz);
    add(0, zz, xz);
    theory.evaluate(d, r.homogeneous, zz, xz);
    add(1, zz, xz);
    theory.evaluate(d, r.graded, zz, xz);
    add(2, zz, xz);
    if (!own.empty()) {
      std::vector<double> mean_zz(data[d].x.size(), 0.0), mean_xz(data[d].x.size(), 0.0);
      for (const LayerStack& stack : own) {
        theory.evaluate(d, stack, zz, xz);
        for (std::size_t i = 0; i < zz.size(); ++i) mean_zz[i] += zz[i] / own.size(), mean_xz[i] += xz[i] / own.size();
      }
      add(3, mean_zz, mean_xz);
    }
    r.by_direction.push_back(chi);
  }
  return r;
}

double per_point(const ChiSquare& chi) { return chi.value / static_cast<double>(chi.points); }

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.2f", v);
  return s;
}

// A difference of chi2 per point judged as docs/error-calibration.md judges a comparison:
// beyond 2 errors from 0 it is decided (the distance rounded to 0.1, as printed).
std::string judged(double difference, double se) {
  const double errors = std::nearbyint(difference / se * 10.0) / 10.0;
  const char* word = !(std::isfinite(errors)) ? "undecided (no error)"
                     : errors < -2.0          ? "graded lower"
                     : errors > 2.0           ? "graded higher"
                                              : "undecided";
  char s[96];
  std::snprintf(s, sizeof s, "%+.1f errors: %s", errors, word);
  return s;
}

std::string with_error(double v, double se) {
  char s[64];
  std::snprintf(s, sizeof s, "%.2f +- %.2f", v, se);
  return s;
}

}  // namespace

std::string graded_table(const std::map<std::string, GradedInput>& by_preparation) {
  std::ostringstream out;
  bool header = false;
  for (const auto& [prep, input] : by_preparation) {
    if (input.profiles.empty() || input.samples.empty()) continue;
    std::vector<analysis::SampledProfile> sampled = input.profiles;
    std::sort(sampled.begin(), sampled.end(),
              [](const auto& a, const auto& b) { return a.profile.theta_deg < b.profile.theta_deg; });
    std::vector<MeasuredProfile> data;
    for (const auto& s : sampled) data.push_back(s.profile);
    const std::vector<std::int64_t> numbers = analysis::sample_numbers(sampled);
    std::vector<std::int64_t> band_numbers;
    for (const SampleBands& s : input.samples) band_numbers.push_back(s.sample);
    std::sort(band_numbers.begin(), band_numbers.end());
    if (band_numbers != numbers)
      throw Error::input("graded elasticity: the stiffness profiles of " + prep + " are not of the profiles' samples (" +
                         std::to_string(band_numbers.size()) + " stiffness profiles, " +
                         std::to_string(numbers.size()) + " samples in the profiles)");
    const MediaChi full = media_chi(data, input.samples);
    // Delete-one-sample jackknife of the totals and their differences.
    std::vector<std::array<double, kMedia + 2>> left_out;  // per point: 4 media, graded - average, graded - fitted
    for (const std::int64_t drop : numbers) {
      std::vector<std::int64_t> pick;
      for (const std::int64_t n : numbers)
        if (n != drop) pick.push_back(n);
      const auto rest = analysis::resampled(sampled, pick, true);
      std::vector<SampleBands> bands;
      for (const SampleBands& s : input.samples)
        if (s.sample != drop) bands.push_back(s);
      if (rest.empty() || bands.empty()) continue;
      const MediaChi m = media_chi(rest, bands);
      std::array<double, kMedia + 2> v{};
      // Without a positive definite sample the last medium has no total: no error either.
      for (int k = 0; k < kMedia; ++k) v[k] = m.own == 0 && k == 3 ? std::nan("") : per_point(m.all[k]);
      v[kMedia] = v[2] - v[1];
      v[kMedia + 1] = v[2] - v[0];
      left_out.push_back(v);
    }
    const auto jackknife = [&](int k) {
      std::vector<double> values;
      for (const auto& v : left_out) values.push_back(v[k]);
      // Calibrated as the error of a mean over samples is (the jackknife of a mean is s / sqrt(n)).
      return values.size() == numbers.size() ? analysis::jackknife_se(values) * analysis::mean_error_factor(values.size())
                                             : std::nan("");
    };
    if (!header) {
      out << "\nGraded elasticity: the stiffness profile as a stack of orthotropic layers (one per band, the "
             "lowest and the highest extended to the bottom and the top, C13 the mean of C13 and C31), "
             "nothing fitted, against the measured profiles; chi2 per point (both components, each point "
             "weighted by its standard error over samples). The totals +- their delete-one-sample jackknife "
             "error (a sample's bands and profile rows left out together, the error bars and the fit redone), "
             "times the Student factor of a mean over samples, sqrt((n - 1) / (n - 3)).\n";
      header = true;
    }
    const double h = data.front().h;
    out << "\n" << prep << ", the stack of the bands' means over " << input.samples.size()
        << " samples (layer 1 the lowest; constants in units of P):\n\n"
           "| layer | height / h | C33 / P | C11/C33 | C13/C33 | C55/C33 |\n|---|---|---|---|---|---|\n";
    double below = 0.0;
    for (std::size_t b = 0; b < full.graded.size(); ++b) {
      const auto& c = full.graded[b].c;
      char row[200];
      std::snprintf(row, sizeof row, "| %zu | %.2f-%.2f | %.1f | %.3f | %.3f | %.3f |\n", b + 1, below / h,
                    (below + full.graded[b].h) / h, c.c33, c.c11 / c.c33, c.c13 / c.c33, c.c55 / c.c33);
      out << row;
      below += full.graded[b].h;
    }
    const OrthotropicConstants& a = full.homogeneous;
    char row[200];
    std::snprintf(row, sizeof row, "| height average | 0.00-1.00 | %.1f | %.3f | %.3f | %.3f |\n", a.c33, a.c11 / a.c33,
                  a.c13 / a.c33, a.c55 / a.c33);
    out << row;
    const bool each = full.own > 0;
    out << "\n| direction | points | homogeneous, fitted | homogeneous, height average | graded, mean bands | "
           "graded, each sample (" << full.own << " of " << input.samples.size() << ") |\n|---|---|---|---|---|---|\n";
    for (std::size_t d = 0; d < data.size(); ++d) {
      const auto& chi = full.by_direction[d];
      out << "| " << direction_tag(data[d].theta_deg) << " | " << chi[0].points;
      for (int m = 0; m < kMedia; ++m) out << " | " << (m == 3 && !each ? "-" : number(per_point(chi[m])));
      out << " |\n";
    }
    out << "| all | " << full.all[0].points;
    for (int m = 0; m < kMedia; ++m)
      out << " | " << (m == 3 && !each ? "-" : with_error(per_point(full.all[m]), jackknife(m)));
    const double to_average = per_point(full.all[2]) - per_point(full.all[1]);
    const double to_fitted = per_point(full.all[2]) - per_point(full.all[0]);
    out << " |\n\n| " << prep << ": difference of chi2 per point | value +- jackknife error | verdict |\n|---|---|---|\n"
        << "| graded, mean bands - homogeneous, height average | " << with_error(to_average, jackknife(kMedia)) << " | "
        << judged(to_average, jackknife(kMedia)) << " |\n"
        << "| graded, mean bands - homogeneous, fitted | " << with_error(to_fitted, jackknife(kMedia + 1)) << " | "
        << judged(to_fitted, jackknife(kMedia + 1)) << " |\n";
  }
  return out.str();
}

}  // namespace gsr::report
