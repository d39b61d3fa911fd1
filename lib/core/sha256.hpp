// SHA-256 (OpenSSL's libcrypto) for artifact checksums and parameter hashes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace gsr {

// Incremental SHA-256: feed bytes with update(), read the hex digest with hex_digest().
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;

  Sha256& update(const void* data, std::size_t size);
  Sha256& update(std::string_view text) { return update(text.data(), text.size()); }
  // Lower-case hex digest; the object cannot be updated afterwards.
  std::string hex_digest();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

std::string sha256_hex(std::string_view text);
// Digest of a whole file; a file that cannot be read is a bad-input gsr::Error.
std::string sha256_file_hex(const std::filesystem::path& path);

}  // namespace gsr
