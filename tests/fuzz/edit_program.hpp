// A fuzzer's input read as a short program of edits to an artifact held as values
// (support/artifact_copy.hpp): values set to edge cases, extents changed, datasets
// reshaped, retyped, deleted, renamed and copied, attributes set, retyped, added and
// deleted. The edited copy is written with every checksum recomputed, so the edits
// reach the schema and the typed readers rather than stopping at a checksum. Any byte
// string is a valid program; the decoding never fails.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "support/artifact_copy.hpp"

namespace gsr::fuzz {

// Reads the input front to back; past its end every read gives 0.
class ByteStream {
 public:
  ByteStream(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool done() const { return at_ >= size_; }
  std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
  std::uint16_t u16() { return static_cast<std::uint16_t>(byte() | (byte() << 8)); }
  std::uint64_t u64();

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

// At most this many edits per input, and no dataset grown past this many values: a
// schema that refuses large extents is tested by extents, not by filling memory.
inline constexpr int kMaxEdits = 8;
inline constexpr std::size_t kMaxValues = std::size_t{1} << 18;

// Applies the program in `in` to `copy`. `names` are path components ("engine", "45deg",
// "value") that renames and new attributes draw from, besides hostile ones ("..", "").
void apply_edits(test_support::ArtifactCopy& copy, ByteStream& in, const std::vector<std::string>& names);

// The path components of every dataset and attribute name of `copy`.
std::vector<std::string> name_parts(const test_support::ArtifactCopy& copy);

}  // namespace gsr::fuzz
