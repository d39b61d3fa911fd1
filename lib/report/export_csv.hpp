// Plain CSV of what the artifacts hold, for plotting and analysis in any tool
// (stages/export.cpp, docs/export.md): the grains and the contacts with their forces of a
// deposit or packing, and a profile's windowed bottom stresses. Plain physical variables
// (positions in [0, W), velocities), not the engine's scaled derivatives; each number in
// the shortest text that reads back as the same double (params::format_number).
#pragma once

#include <string>

#include "artifact/reader.hpp"
#include "dem/engine.hpp"

namespace gsr::report {

// id,x,y,radius,theta,vx,vy,omega,fixed  (one line per disc; fixed = 1: the bottom line)
std::string grains_csv(const dem::Engine& engine);
// i,j,x_i,y_i,x_j,y_j,normal_x,normal_y,f_n,f_t  (one line per touching contact; (x_j, y_j)
// is j's image nearest to i, so the segment is drawn across the periodic edge; the normal
// points from i to j; f_n > 0 pushes the discs apart; f_t along (-normal_y, normal_x))
std::string contacts_csv(const dem::Engine& engine);
// x_over_h,h_sigma_zz,h_se_zz,h_sigma_xz,h_se_xz  (a gsr.profile artifact)
std::string profile_csv(const artifact::ArtifactReader& profile);

}  // namespace gsr::report
