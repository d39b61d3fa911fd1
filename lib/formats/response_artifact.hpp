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
  std::vector<std::uint64_t> load_disc;    // per load point: the disc loaded
  double linearity_tolerance = 0.0;
};
ResponseData read_response(const artifact::ArtifactReader& in);

// What response-summary prints: each load point's audit and sum rule, the linearity check,
// and the rows of the dynamic audit when the response has one. Every per-point vector has
// one element per load point (the schema checks it before this reads).
struct ResponseAudit {
  double mean_grain_weight = 0.0, force = 0.0, direction_deg = 0.0;
  double linearity_relative_difference = 0.0, linearity_tolerance = 0.0;
  std::uint64_t nonlinear_count = 0;
  std::vector<std::uint64_t> contacts_made, contacts_broken, network_gained, network_lost, sliding_contacts;
  std::vector<std::uint64_t> ramp_steps, relaxation_steps, polish_opened, polish_at_coulomb, polish_new_overlaps;
  std::vector<double> largest_changed_force, force_x, force_y, sum_delta_fx, sum_delta_fy;
  std::vector<std::uint8_t> linear;
  struct DynamicRow {
    std::uint64_t load_point = 0, contacts_made = 0, contacts_broken = 0, sliding_contacts = 0;
    double relative_difference = 0.0;
    bool linear = false;
  };
  std::vector<DynamicRow> dynamic_audit;  // empty: no dynamic audit
};
ResponseAudit read_response_audit(const artifact::ArtifactReader& in);

// Figure 7's data: the contacts of the designated load point, their centres and normal
// forces before and after, and where the load was applied.
struct Figure7Data {
  std::vector<double> x_i, y_i, x_j, y_j, f_n_before, f_n_after;
  double force = 0.0, width = 0.0, direction_deg = 0.0, mean_diameter = 0.0;
  double load_x = 0.0, load_y = 0.0;
};
Figure7Data read_figure7(const artifact::ArtifactReader& in);

}  // namespace gsr::response
