// Graded elasticity against the measured profiles (docs/results-graded.md): whether the
// stiffness profile of network-stiffness --bands, as a stack of orthotropic layers with
// nothing fitted (analysis/orthotropic_layer.hpp, LayerStack), predicts a preparation's
// bottom stress profiles better than a homogeneous layer does.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "analysis/bootstrap.hpp"
#include "analysis/orthotropic_layer.hpp"

namespace gsr::report {

// One packing's stiffness profile: its bands from the bottom up, each with its extent as
// fractions of the packing's height (0 the bottom, 1 the top) and its constants in units of
// P, C13 the symmetric part (C13 + C31) / 2 of the measurement.
struct SampleBands {
  std::int64_t sample = 0;  // the packing's sample number
  std::vector<double> lo, hi;
  std::vector<analysis::OrthotropicConstants> c;
};

struct GradedInput {
  std::vector<SampleBands> samples;                 // all of one band count
  std::vector<analysis::SampledProfile> profiles;  // one per direction, any order, of the same samples
};

// The stack of a stiffness profile for a layer of thickness h: one layer per band, the
// lowest reaching down to the bottom and the highest up to the top (the clamped layers of
// the measurement take the constants of the band next to them).
analysis::LayerStack stack_of(const SampleBands& bands, double h);

// The preparations' bands averaged over samples (each constant and each band edge).
SampleBands mean_bands(const std::vector<SampleBands>& samples);

// Markdown: per preparation with profiles, the mean stack, then chi2 per point (both
// components, each point weighted by its standard error over samples) per direction and in
// all of four media: a homogeneous layer fitted to the profiles (the three ratios), a
// homogeneous layer of the stack's height-averaged constants, the stack of the mean bands,
// and each sample's own stack with the predicted profiles averaged over the samples (a
// sample with a band that is not positive definite left out, and counted). The totals and
// their differences come with the delete-one-sample jackknife error (a sample's bands and
// profile rows left out together, the error bars those of the remaining samples, the fit
// redone), times the Student factor of a mean over samples (the jackknife of a mean is
// s / sqrt(n); docs/error-calibration.md), and each difference with its verdict: beyond 2
// errors from 0 "graded lower" or "graded higher", else "undecided". The stiffness
// profiles' samples must be the profiles' samples.
std::string graded_table(const std::map<std::string, GradedInput>& by_preparation);

}  // namespace gsr::report
