// What an artifact holds, independent of HDF5: typed datasets and root attributes, and
// the checksums over them. Shared by the writer and the reader so both compute exactly
// the same digests.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace gsr::artifact {

enum class ElementType { f64, i64, u64, u8 };

template <class T>
constexpr ElementType element_type_of();
template <> constexpr ElementType element_type_of<double>() { return ElementType::f64; }
template <> constexpr ElementType element_type_of<std::int64_t>() { return ElementType::i64; }
template <> constexpr ElementType element_type_of<std::uint64_t>() { return ElementType::u64; }
template <> constexpr ElementType element_type_of<std::uint8_t>() { return ElementType::u8; }

const char* element_type_name(ElementType type);  // "f64", ...
std::size_t element_size(ElementType type);

// A root attribute value.
using AttributeValue = std::variant<std::string, std::int64_t, std::uint64_t, double>;

// Names of the root attributes every artifact carries (docs/artifacts.md).
namespace attr {
inline constexpr const char* format = "format";
inline constexpr const char* format_version = "format_version";
inline constexpr const char* stage = "stage";
inline constexpr const char* program_version = "program_version";
inline constexpr const char* parameters = "parameters";
inline constexpr const char* parameters_sha256 = "parameters_sha256";
inline constexpr const char* seed = "seed";
inline constexpr const char* input_sha256sums = "input_sha256sums";
inline constexpr const char* content_sha256 = "content_sha256";
// Per dataset.
inline constexpr const char* units = "units";
inline constexpr const char* description = "description";
inline constexpr const char* sha256 = "sha256";
}  // namespace attr

// SHA-256 of one dataset: its name, element type, shape, units, description and raw
// little-endian bytes. Stored on the dataset, so a reader can say which one is damaged.
std::string dataset_digest(const std::string& name, ElementType type,
                           const std::vector<std::uint64_t>& shape, const std::string& units,
                           const std::string& description, const void* bytes, std::size_t size);

// content_sha256: over the dataset digests in name order, then the root attributes in
// name order. It leaves out content_sha256 itself, program_version and input_sha256sums
// (whose file checksums change with the inputs' version stamps), so two builds that
// compute the same numbers give the same content_sha256.
std::string content_digest(const std::map<std::string, std::string>& dataset_digests,
                           const std::map<std::string, AttributeValue>& attributes);

}  // namespace gsr::artifact
