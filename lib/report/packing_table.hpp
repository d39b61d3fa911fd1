// Statistics over the equilibrated packings of a workflow: per preparation, the mean and
// standard error over samples of the solid fraction, contact number, thickness, steps
// to equilibrium and fabric coefficients, and the sample-averaged angle distributions
// (figure 6).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace gsr::report {

struct MeanError {
  double mean = 0.0;
  double error = 0.0;  // calibrated standard error of the mean over samples (NaN below 4 samples)
};
MeanError mean_error(const std::vector<double>& values);

struct PreparationSummary {
  std::string preparation;
  std::size_t samples = 0;
  MeanError phi, z, h, steps, a2, a4;
  std::vector<double> angles_deg;                // bin centres
  std::vector<MeanError> contact_angle_density;  // per bin, over samples
  std::vector<MeanError> force_angle_density;
};

// Reads every packing.h5 (verified) and groups them by their `preparation` attribute.
std::map<std::string, PreparationSummary> summarize_packings(const std::vector<std::filesystem::path>& packings);

// Markdown table with the paper's values beside ours.
std::string markdown_table(const std::map<std::string, PreparationSummary>& summaries);

// Columns: angle_deg, contact density, its error, force density, its error (one line per
// bin, the first bin repeated at 180 degrees to close a polar plot).
std::string angle_table(const PreparationSummary& summary);

// The layer in `bands` equal height bands (analysis::band_microstructure): per preparation
// and band the solid fraction, the contact number Z and the fabric a2, a4 (mean +- calibrated
// standard error over samples), as Markdown.
std::string band_table(const std::vector<std::filesystem::path>& packings, int bands);

}  // namespace gsr::report
