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
// error bars kept; empty if some direction got no overload. With `redraw_errors`, the error bars are those of the draw itself (the standard error over
// the drawn rows, repeats counted, as coarse-grain computes them over samples): the fit's
// weights are then resampled with its data.
std::vector<MeasuredProfile> resampled(const std::vector<SampledProfile>& profiles,
                                       const std::vector<std::int64_t>& pick, bool redraw_errors = false);

// Draws of as many samples as there are, with replacement; a draw that leaves a direction
// without overloads is drawn again (at most 1000 times, else the replicates are empty).
// fit(data) returns `numbers` values; the result holds, per number, its value on each
// draw (`resamples` of them; none for `resamples` < 2).
using ProfileFit = std::function<std::vector<double>(const std::vector<MeasuredProfile>&)>;
using Replicates = std::vector<std::vector<double>>;  // [number][draw]
Replicates bootstrap_replicates(const std::vector<SampledProfile>& profiles, std::int64_t resamples,
                                RandomStream& rng, std::size_t numbers, const ProfileFit& fit,
                                bool redraw_errors = false);

// The delete-one-sample jackknife: per number, its value with each sample left out (in
// sample_numbers order); empty if leaving some sample out empties a direction.
Replicates jackknife_replicates(const std::vector<SampledProfile>& profiles, std::size_t numbers,
                                const ProfileFit& fit);
// The jackknife standard error sqrt((n - 1) / n sum (v_i - mean)^2) of n leave-one-out values.
double jackknife_se(const std::vector<double>& leave_one_out);

// The standard deviation of replicates (n - 1 in the denominator); 0 for fewer than 2.
double replicate_sd(const std::vector<double>& replicates);

// The standard deviation of each number's replicates (n - 1 in the denominator), the error
// bars kept: the bootstrap error without uncertainty.hpp's estimate (bias, fewer than 4
// samples). 0 without replicates (`resamples` < 2), NaN when no draw was possible.
std::vector<double> bootstrap_se(const std::vector<SampledProfile>& profiles, std::int64_t resamples,
                                 RandomStream& rng, std::size_t numbers, const ProfileFit& fit);

}  // namespace gsr::analysis
