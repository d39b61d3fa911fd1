// The schema of an artifact kind: every dataset and root attribute it may hold, with the
// element type, the extents (written in terms of named sizes that all datasets and
// attributes using them must agree on), and the value constraints its consumers rely
// on. A file whose checksums were recomputed after an edit ("resealed") passes the
// checksum test; the schema refuses what no stage could have written, before any
// consumer indexes one dataset by another's length. The schemas themselves are declared
// in formats/schemas.cpp; docs/artifacts.md lists them.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "artifact/content.hpp"

namespace gsr::artifact {

class ArtifactReader;

// The values a dataset's elements or a numeric attribute may take.
enum class Bound {
  any,          // integers: their element type is their range
  finite,       // any finite number
  positive,     // finite, > 0
  nonnegative,  // finite, >= 0
  fraction,     // finite, in (0, 1]
  poisson,      // plane-strain Poisson ratio: finite, in [-1, 0.5]
  poisson_2d,   // 2D Poisson ratio: finite, in [-1, 1]
  angle,        // load direction in degrees: finite, in [-180, 180]
  flag,         // 0 or 1
  count,        // an integer >= 1
  damping_ratio,  // finite, in [0, 10] (core/workflow.hpp: the explicit integrators' stable range)
};

// One extent of a dataset: `factor` times the named size (`size` empty: the fixed
// number `factor`). The first dataset or attribute that uses a size sets it.
struct Extent {
  std::string_view size;
  std::uint64_t factor = 1;
};
inline constexpr Extent sized(std::string_view size, std::uint64_t factor = 1) { return {size, factor}; }
inline constexpr Extent fixed(std::uint64_t n) { return {{}, n}; }

// A dataset name may hold placeholders, each one whole path segment: "{dir}" is a load
// direction ("0deg", "m15deg", "22p5deg"), "{a|b|c}" one of the listed words.
struct DatasetRule {
  std::string_view name;
  ElementType type = ElementType::f64;
  std::vector<Extent> shape;
  Bound bound = Bound::finite;
  bool nan_allowed = false;   // NaN means "not available" here
  bool required = true;
  bool increasing = false;    // strictly increasing (a grid)
  std::string_view below{};   // integers: an index, below this size
};

enum class AttributeType { text, f64, i64, u64 };

// A root attribute; the name may end in a "{dir}" segment after an underscore
// ("errors_{dir}").
struct AttributeRule {
  std::string_view name;
  AttributeType type = AttributeType::f64;
  Bound bound = Bound::finite;
  bool nan_allowed = false;
  bool required = true;
  std::string_view equals_size{};  // an integer attribute that sets or must equal this size
  std::string_view below{};        // an integer attribute that indexes this size
};

struct Schema {
  std::string_view format;
  std::vector<DatasetRule> datasets;
  std::vector<AttributeRule> attributes;
  // Constraints between values that the rules cannot say (a total and its parts, ...);
  // throws a bad-input gsr::Error. May be null.
  void (*relations)(const ArtifactReader&) = nullptr;
};

// Throws a bad-input gsr::Error naming the file, the dataset or attribute, the value and
// what was expected: for a dataset or attribute the schema does not list, one it requires
// and the file lacks, another element type, rank or extent, and a value out of range.
void check_schema(const ArtifactReader& artifact, const Schema& schema);

// Does `name` match the rule's pattern (placeholders included)?
bool name_matches(std::string_view pattern, std::string_view name);

}  // namespace gsr::artifact
