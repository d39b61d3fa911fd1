// The tables of response-summary: one line per load point of response-<dir>.h5 files (the
// linear-regime audit, the sum rules and the steps) as a whitespace table, with one
// comment line per audited load point of a static response; and figure 7's table, the
// contact-force changes of one response's designated load point.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "artifact/reader.hpp"

namespace gsr::report {

// Every input read and checked before the table is returned.
std::string response_summary(const std::vector<std::filesystem::path>& inputs);

// Block 0, one line per contact of the designated load point (x_i y_i dx dy change/F0),
// x shifted periodically so that the load grain sits at the middle of the width (as in
// the paper's figure); block 1, the arrow of the applied force F0.
std::string figure7_table(const artifact::ArtifactReader& response);

}  // namespace gsr::report
