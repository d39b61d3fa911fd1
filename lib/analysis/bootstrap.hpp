// Bootstrap errors over samples for fits of response profiles. A profile of one load
// direction comes with the mean profile of each sample (and its number of linear
// overloads); a bootstrap draw picks samples with replacement, the SAME draw for every
// direction (the directions of one sample share its packing), refits, and the standard
// deviation of the fitted numbers over the draws is their error.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "analysis/elastic_fit.hpp"
#include "core/rng.hpp"

namespace gsr::analysis {

// One direction's profile with its per-sample rows.
struct SampledProfile {
  MeasuredProfile profile;                         // the mean over all samples, with its error bars
  std::vector<std::vector<double>> sample_zz, sample_xz;  // per sample, on profile.x
  std::vector<double> sample_weight;               // linear overloads per sample
  std::vector<std::int64_t> sample_number;         // of each row
};

// Every sample number of any direction, ascending, without repeats.
std::vector<std::int64_t> sample_numbers(const std::vector<SampledProfile>& profiles);

// The profiles of every direction averaged (weighted by overloads) over the drawn sample
// numbers `pick` (repeats count again; a sample a direction lacks adds nothing there),
// error bars kept; empty if some direction got no overload.
std::vector<MeasuredProfile> resampled(const std::vector<SampledProfile>& profiles,
                                       const std::vector<std::int64_t>& pick);

// Draws of as many samples as there are, with replacement; a draw that leaves a direction
// without overloads is drawn again (at most 1000 times, else every error is NaN). For
// `resamples` < 2 every error is 0. fit(data) returns `numbers` values.
using ProfileFit = std::function<std::vector<double>(const std::vector<MeasuredProfile>&)>;
std::vector<double> bootstrap_se(const std::vector<SampledProfile>& profiles, std::int64_t resamples,
                                 RandomStream& rng, std::size_t numbers, const ProfileFit& fit);

}  // namespace gsr::analysis
