#include "artifact/content.hpp"

#include <bit>
#include <cstring>

#include "core/sha256.hpp"

namespace gsr::artifact {

static_assert(std::endian::native == std::endian::little,
              "artifacts store little-endian numbers; a big-endian port needs byte swaps here");

const char* element_type_name(ElementType type) {
  switch (type) {
    case ElementType::f64: return "f64";
    case ElementType::i64: return "i64";
    case ElementType::u64: return "u64";
    case ElementType::u8: return "u8";
  }
  return "?";
}

std::size_t element_size(ElementType type) { return type == ElementType::u8 ? 1 : 8; }

std::string dataset_digest(const std::string& name, ElementType type,
                           const std::vector<std::uint64_t>& shape, const std::string& units,
                           const std::string& description, const void* bytes, std::size_t size) {
  Sha256 hash;
  std::string header = "dataset\n" + name + "\n" + element_type_name(type) + "\n";
  for (std::uint64_t extent : shape) header += std::to_string(extent) + " ";
  header += "\n" + units + "\n" + description + "\n";
  hash.update(header);
  hash.update(bytes, size);
  return hash.hex_digest();
}

std::string content_digest(const std::map<std::string, std::string>& dataset_digests,
                           const std::map<std::string, AttributeValue>& attributes) {
  Sha256 hash;
  for (const auto& [name, digest] : dataset_digests) hash.update("D " + name + " " + digest + "\n");
  for (const auto& [name, value] : attributes) {
    // Provenance that changes with the build, not with what the artifact says: the
    // version stamp, and the checksums of the input files (which carry their own stamps).
    if (name == attr::content_sha256 || name == attr::program_version || name == attr::input_sha256sums) continue;
    std::string line = "A " + name + " ";
    if (const auto* s = std::get_if<std::string>(&value)) {
      line += "s " + std::to_string(s->size()) + " " + *s;
    } else if (const auto* i = std::get_if<std::int64_t>(&value)) {
      line += "i " + std::to_string(*i);
    } else if (const auto* u = std::get_if<std::uint64_t>(&value)) {
      line += "u " + std::to_string(*u);
    } else {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &std::get<double>(value), sizeof bits);
      line += "f " + std::to_string(bits);
    }
    hash.update(line + "\n");
  }
  return hash.hex_digest();
}

}  // namespace gsr::artifact
