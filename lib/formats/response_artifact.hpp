// The response artifact (format gsr.response, one per sample and load direction): for
// every load point the forces on the bottom grains before and after the overload, their
// change, each bottom grain's horizontal offset from the load point (nearest periodic
// image), the linear-regime audit; the linearity check (F0 vs F0/2) and the change of
// every contact force (figure 7), both for the designated load point. docs/artifacts.md
// lists the datasets.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "artifact/reader.hpp"
#include "artifact/types.hpp"
#include "artifact/writer.hpp"
#include "response/overload.hpp"

namespace gsr::response {

inline const artifact::ArtifactType& kResponseType = artifact::kResponseType;

void write_response(artifact::ArtifactWriter& out, const Reference& ref, const std::vector<OverloadResult>& loads,
                    const OverloadResult& half, const LinearityCheck& linearity);

// The dynamic audit of a static response: load point audited[k] also run by the dynamic
// method (dynamic[k]), which differs from the static response by difference[k]
// (response_difference); datasets dynamic_audit/*.
void write_dynamic_audit(artifact::ArtifactWriter& out, const std::vector<std::size_t>& audited,
                         const std::vector<double>& difference, const std::vector<OverloadResult>& dynamic);

// What coarse-graining reads back.
struct ResponseData {
  double width = 0.0, layer_thickness = 0.0, mean_diameter = 0.0;
  double force = 0.0, direction_deg = 0.0;
  std::size_t load_points = 0, bottom_grains = 0;
  std::vector<double> offset_x;            // [load point][bottom grain]
  std::vector<double> delta_fx, delta_fy;  // same layout
  std::vector<std::uint8_t> linear;        // per load point
};
ResponseData read_response(const artifact::ArtifactReader& in);

}  // namespace gsr::response
