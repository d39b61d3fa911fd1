// The bottom stress profile of one preparation and load direction from the response
// artifacts of its samples, as coarse-grain makes it: the responses are checked to be of
// one preparation, one direction and distinct samples (else an input error naming the
// file), the overloads the audit kept in the linear regime are gathered (all of them with
// all_overloads), and the paper's window sum (analysis/coarse_grain.hpp) runs on the grid
// the parameters give, over |x| <= min(x_over_h_max h, W / 2).
#pragma once

#include <filesystem>
#include <vector>

#include "analysis/coarse_grain.hpp"
#include "core/workflow.hpp"
#include "formats/profile_artifact.hpp"

namespace gsr::analysis {

struct ResponseProfile {
  ProfileHeader header;
  std::vector<double> grid;  // x, not divided by h
  Profile profile;
};

ResponseProfile profile_of_responses(const std::vector<std::filesystem::path>& responses,
                                     const CoarseGrainParams& params, bool all_overloads);

}  // namespace gsr::analysis
