// The table of periodic-cell (response/periodic_cell.hpp) as Markdown: per packing the
// stiffness of the layer and of its gravity-free periodic cell, each measured the ways
// clamp_test() measures it, and per preparation and measurement the mean +- calibrated
// error over samples of (C31 - C13) / C33, with whether it is told apart from 0.
#pragma once

#include <string>
#include <vector>

#include "response/periodic_cell.hpp"

namespace gsr::report {

struct ClampTestRow {
  std::string preparation, sample;  // "rain-like", "s01"
  response::ClampTest test;
};

std::string periodic_cell_table(const std::vector<ClampTestRow>& rows);

}  // namespace gsr::report
