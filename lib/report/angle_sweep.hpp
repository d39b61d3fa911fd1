// The load-angle sweep (make angles) as angles.md and its gnuplot tables, from the sweep's
// artifacts: the profile-<dir>.h5 of every preparation, their fit-sweep.h5 (both
// elasticity fits over all directions) and, for the superposition test, the
// response-<dir>.h5 of every sample. The tables: <prep>-<dir>.dat (the profile: x/h,
// h sigma_zz/F0, se, h sigma_xz/F0, se), <prep>-fit-<dir>.dat (x/h, isotropic zz, xz,
// orthotropic zz, xz) and <prep>-peaks.dat (one row per direction, columns named in its
// header).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "artifact/reader.hpp"

namespace gsr::report {

struct AngleSweepOutput {
  std::string markdown;                        // angles.md
  std::map<std::string, std::string> tables;   // file name -> text
};

// Every input checked and read before anything is returned; an input of another kind, two
// fits of one preparation or responses of one sample at different load points are
// bad-input errors naming the file or the key.
AngleSweepOutput angle_sweep(const std::vector<artifact::ArtifactReader>& readers);

}  // namespace gsr::report
