// An artifact held in memory as plain values -- every dataset with its type, shape, units
// and description, every root attribute -- so that a test can edit it freely and write
// it back with every checksum recomputed (a "resealed" edit, which the checksums cannot
// see). The test fixture reseal_artifact and the fuzzers of the readers use it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "artifact/reader.hpp"
#include "artifact/writer.hpp"

namespace gsr::test_support {

using Values = std::variant<std::vector<double>, std::vector<std::int64_t>, std::vector<std::uint64_t>,
                            std::vector<std::uint8_t>>;

struct DatasetCopy {
  std::string name;
  std::vector<std::uint64_t> shape;  // multiplies out to the number of values
  std::string units;
  std::string description;
  Values values;
};

struct ArtifactCopy {
  artifact::ArtifactType type;
  artifact::Provenance provenance;  // stage, parameters and seed; the writer derives the rest
  std::vector<DatasetCopy> datasets;  // in name order
  std::vector<std::pair<std::string, artifact::AttributeValue>> attributes;  // besides the provenance
};

// Reads an artifact by its checksums alone (no schema: it may itself be an edited copy).
ArtifactCopy read_copy(const std::filesystem::path& path);

// Writes `copy` to `path` (through PATH.tmp) with every checksum computed afresh.
void write_copy(const ArtifactCopy& copy, const std::filesystem::path& path);

// The number of values of a dataset.
std::size_t value_count(const DatasetCopy& d);

}  // namespace gsr::test_support
