// The table of network-stiffness: the plane-strain stiffness of each packing measured on
// its contact network (response/network_stiffness.hpp), nothing fitted, as Markdown: per
// packing C33 / P and the ratios to C33; per preparation their mean +- standard error over
// samples; the same for each half of the layer alone; and, for the preparations whose
// profiles are given, the chi2 per point of the profiles that orthotropic elasticity
// predicts with the mean ratios against the measured ones (docs/angles.md).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace gsr::report {

// inputs: packing.h5 files (any preparations) and profile-<dir>.h5 files; anything else is
// a bad-input error. A packing too thin for the clamps gets a "not measured" row. warn is
// called for a packing whose polish did not reach its tolerance.
std::string stiffness_table(const std::vector<std::filesystem::path>& inputs,
                            const std::function<void(const std::string&)>& warn);

// The stiffness profile of network-stiffness --bands: per packing (packing.h5 files only)
// and band the constants of response::network_stiffness_profile, then per preparation
// their mean +- standard error over samples.
std::string stiffness_profile_table(const std::vector<std::filesystem::path>& inputs, int bands,
                                    double clamp_over_d, double margin_over_d,
                                    const std::function<void(const std::string&)>& warn);

}  // namespace gsr::report
