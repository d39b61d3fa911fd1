// Opens an artifact and verifies it before anything is used: it is an HDF5 file, not
// truncated, of the expected format and version, and every dataset matches its
// checksum and content_sha256 matches the whole. Every failure is a bad-input
// gsr::Error (exit code 2) naming the file and, for damaged data, the dataset.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "artifact/content.hpp"
#include "artifact/writer.hpp"

namespace gsr::artifact {

struct DatasetInfo {
  ElementType type = ElementType::f64;
  std::vector<std::uint64_t> shape;
  std::string units;
  std::string description;
};

class ArtifactReader {
 public:
  // Opens and verifies; `expected` empty format = accept any artifact format.
  static ArtifactReader open(const std::filesystem::path& path, const ArtifactType& expected);
  static ArtifactReader open_any(const std::filesystem::path& path);
  // open() first reads the file in a forked child, so that a crash of the HDF5 library on
  // a damaged file is bad input, not a crash of the stage (on by default). The readers'
  // fuzzers turn it off: they must see a crash, not survive it.
  static void set_crash_guard(bool on);

  const std::filesystem::path& path() const { return path_; }
  std::string format() const { return text(attr::format); }
  std::int64_t format_version() const { return integer(attr::format_version); }
  std::string content_sha256() const { return text(attr::content_sha256); }

  bool has(const std::string& dataset) const { return datasets_.contains(dataset); }
  std::vector<std::string> dataset_names() const;
  const DatasetInfo& info(const std::string& dataset) const;

  // Dataset contents; a missing dataset or another element type is a bad-input error.
  std::vector<double> doubles(const std::string& dataset) const { return values<double>(dataset); }
  std::vector<std::int64_t> int64s(const std::string& dataset) const { return values<std::int64_t>(dataset); }
  std::vector<std::uint64_t> uint64s(const std::string& dataset) const { return values<std::uint64_t>(dataset); }
  std::vector<std::uint8_t> uint8s(const std::string& dataset) const { return values<std::uint8_t>(dataset); }

  // Root attributes; missing or of another type is a bad-input error.
  const std::map<std::string, AttributeValue>& attributes() const { return attributes_; }
  std::string text(const std::string& name) const;
  // A text attribute that must be one of `allowed` (e.g. a preparation, which names files).
  std::string choice(const std::string& name, const std::vector<std::string>& allowed) const;
  std::int64_t integer(const std::string& name) const;
  std::uint64_t unsigned_integer(const std::string& name) const;
  double number(const std::string& name) const;

 private:
  struct Dataset {
    DatasetInfo info;
    std::vector<unsigned char> bytes;
  };
  explicit ArtifactReader(std::filesystem::path path) : path_(std::move(path)) {}
  void load(const ArtifactType& expected);
  // Reads the file once in a forked copy of this process; a crash there is bad input.
  static void survive_reading(const std::filesystem::path& path, const ArtifactType& expected);
  const Dataset& dataset(const std::string& name, ElementType type) const;
  const AttributeValue& attribute(const std::string& name) const;

  template <class T>
  std::vector<T> values(const std::string& name) const {
    const Dataset& d = dataset(name, element_type_of<T>());
    std::vector<T> out(d.bytes.size() / sizeof(T));
    if (!out.empty()) std::memcpy(out.data(), d.bytes.data(), d.bytes.size());
    return out;
  }

  std::filesystem::path path_;
  std::map<std::string, Dataset> datasets_;
  std::map<std::string, AttributeValue> attributes_;
};

}  // namespace gsr::artifact
