// A profile artifact (coarse-grain's gsr.profile) as the elastic fits read it: the mean
// bottom stresses and their errors between samples.
#pragma once

#include "analysis/elastic_fit.hpp"
#include "artifact/reader.hpp"

namespace gsr::analysis {

inline MeasuredProfile read_measured_profile(const artifact::ArtifactReader& in) {
  MeasuredProfile p;
  p.theta_deg = in.number("direction_deg");
  p.h = in.number("layer_thickness");
  p.window = in.number("window");
  p.period = in.number("width");
  p.x = in.doubles("profile/x");
  p.zz = in.doubles("profile/sigma_zz");
  p.xz = in.doubles("profile/sigma_xz");
  p.se_zz = in.doubles("profile/se_samples_zz");
  p.se_xz = in.doubles("profile/se_samples_xz");
  return p;
}

}  // namespace gsr::analysis
