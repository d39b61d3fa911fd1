// The tables of stiffness-table from the stiffness artifacts of network-stiffness
// (formats/stiffness_artifact.hpp; the static solves are network-stiffness's), as Markdown:
// per packing C33 / P and the ratios to C33; per preparation their mean +- standard error
// over samples; the same for each half of the layer alone; and, for the preparations whose
// profiles are given, the chi2 per point of the profiles that orthotropic elasticity
// predicts with the mean ratios against the measured ones (docs/angles.md).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace gsr::report {

// inputs: stiffness.h5 files of the whole layer (bands 0; any preparations) and
// profile-<dir>.h5 files; anything else is a bad-input error. A packing too thin for the
// clamps has a "not measured" row. warn is called for a packing whose polish did not reach
// its tolerance.
std::string stiffness_table(const std::vector<std::filesystem::path>& inputs,
                            const std::function<void(const std::string&)>& warn);

// The stiffness profile: stiffness artifacts of network-stiffness --bands N (all of one N),
// per packing and band the constants, then per preparation their mean +- standard error
// over samples; with profile-<dir>.h5 files among the inputs, graded elasticity against
// them (report/graded_table.hpp).
std::string stiffness_profile_table(const std::vector<std::filesystem::path>& inputs,
                                    const std::function<void(const std::string&)>& warn);

}  // namespace gsr::report
