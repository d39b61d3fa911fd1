// What a golden list records of each dataset, and how two artifacts differ value by value.
// A content checksum says only "same or not"; these say how much: a dataset whose sum of
// |v| agrees to ~1e-16 relative differs in its last bits (another CPU or libm path), one
// that differs at 1e-6 has other numbers.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "artifact/reader.hpp"

namespace gsr::artifact {

struct DatasetFingerprint {
  std::string name;
  std::string sha256;        // of the little-endian bytes of the values
  std::uint64_t count = 0;   // number of values
  double sum_abs = 0.0;      // sum of |v| in storage order (NaN if any value is NaN)
  double max_abs = 0.0;      // largest |v|
};

// Every dataset of the artifact, in name order.
std::vector<DatasetFingerprint> fingerprints(const ArtifactReader& artifact);

// The first value that differs between the same dataset of two artifacts.
struct ValueDifference {
  std::uint64_t index = 0;   // flat index (row-major)
  double a = 0.0, b = 0.0;   // the two values (integers as doubles)
  double relative = 0.0;     // |a - b| / max(|a|, |b|)
  std::int64_t ulps = 0;     // distance in units in the last place (doubles only)
  bool layout_differs = false;  // other element type or count (then only the counts are set)
  std::uint64_t count_a = 0, count_b = 0;
};
// Empty if the values are the same bits; an element type or count that differs is reported
// as layout_differs.
std::optional<ValueDifference> first_difference(const ArtifactReader& a, const ArtifactReader& b,
                                                const std::string& dataset);

}  // namespace gsr::artifact
