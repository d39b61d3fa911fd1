// The stiffness artifact (network-stiffness's gsr.stiffness, one per packing): what
// response::measure_packing_stiffness measured, which the stiffness tables read. The schema
// (formats/schemas.cpp) has checked every extent and range before this reads.
//
//   attributes  preparation, sample (the packing's), bands (0: the whole layer and its
//               halves), strain, clamp_over_d, margin_over_d (the measurement's options),
//               not_measured_{whole|lower_half|upper_half} (why a part was not measured)
//   layer/pressure       P, the mobile grains' weight per unit width
//   parts/constants      [whole, lower half, upper half] x [C11, C13, C31, C33, C55]
//                        (NaN: not measured)
//   parts/counts         the same parts x [free grains, measured contacts, polish
//                        iterations, contacts at Coulomb, contacts opened]
//   parts/converged      per part, every polish reached its tolerance
//   bands/...            with bands > 0, per band: constants (as above), y_lo, y_hi,
//                        zz_strain, grains, contacts; frame (the mobile grains' y extent);
//                        status [converged, contacts at Coulomb, contacts opened]
#pragma once

#include <cstdint>
#include <string>

#include "artifact/reader.hpp"
#include "artifact/writer.hpp"
#include "response/network_stiffness.hpp"

namespace gsr::response {

struct StiffnessRecord {
  std::string preparation;
  std::int64_t sample = 0;
  PackingStiffness measured;
};

void write_stiffness(artifact::ArtifactWriter& out, const std::string& preparation, std::int64_t sample,
                     const PackingStiffness& measured);
StiffnessRecord read_stiffness(const artifact::ArtifactReader& in);

}  // namespace gsr::response
