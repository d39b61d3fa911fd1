// The schema of every artifact kind (deposit, packing, response, profile, fit; the
// fit-sweep is a fit) and the one way stages open an artifact: checksums first
// (artifact/reader.hpp), then the whole schema (artifact/schema.hpp), so that no
// consumer sees a dataset whose extents disagree with another's, a value out of its
// range, or a name the kind does not have. docs/artifacts.md lists the schemas.
#pragma once

#include <filesystem>
#include <string_view>

#include "artifact/reader.hpp"
#include "artifact/schema.hpp"

namespace gsr::formats {

// The schema of an artifact format ("gsr.fit"); null for a format the pipeline does not have.
const artifact::Schema* schema_of(std::string_view format);

// Opens an artifact of the expected kind, verified and checked against its schema; every
// failure is a bad-input gsr::Error (exit code 2) naming the file and the dataset or attribute.
artifact::ArtifactReader open(const std::filesystem::path& path, const artifact::ArtifactType& kind);
// The same for an artifact of any pipeline kind (its format attribute picks the schema).
// `checksums_only`: a format without a schema is verified by its checksums alone
// (artifact-check verifies any artifact); otherwise it is refused.
enum class UnknownFormat { refused, checksums_only };
artifact::ArtifactReader open_any(const std::filesystem::path& path, UnknownFormat unknown = UnknownFormat::refused);

// Checks an opened artifact against the schema of its format.
void check(const artifact::ArtifactReader& reader);

}  // namespace gsr::formats
