// Writes one artifact: an HDF5 file with typed datasets (units and a description on
// each) and provenance attributes at the root.
//
//   ArtifactWriter out("runs/ci/rain-like/s01/deposit.h5", {"gsr.deposit", 1},
//                      {.stage = "prepare", .parameters = text, .seed = seed, .inputs = {}});
//   out.write("grains/radius", radii, {n}, "length", "disc radius");
//   out.commit();   // content_sha256, close, rename to the final name
//
// The file is written to "<name>.tmp" and renamed only by commit(); if the writer is
// destroyed before commit() (an exception midway), the temporary file is removed and
// nothing appears at the final name. Files are byte-identical for identical content:
// no timestamps (obj_track_times off everywhere), fixed order, default version bounds.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "artifact/content.hpp"
#include "artifact/hdf5_handle.hpp"

namespace gsr::artifact {

// The kind of artifact: readers insist on the same name and version.
struct ArtifactType {
  std::string format;   // e.g. "gsr.packing"
  std::int64_t version = 1;
};

struct Provenance {
  std::string stage;                          // the stage that wrote it
  std::string parameters;                     // canonical parameter text of the stage
  std::uint64_t seed = 0;                     // the stage's derived seed (0 if none)
  std::vector<std::filesystem::path> inputs;  // input files; SHA-256 and path relative to the artifact's folder are recorded
};

class ArtifactWriter {
 public:
  ArtifactWriter(std::filesystem::path final_path, ArtifactType type, Provenance provenance);
  ArtifactWriter(const ArtifactWriter&) = delete;
  ArtifactWriter& operator=(const ArtifactWriter&) = delete;
  ~ArtifactWriter();

  // A dataset named by a '/'-separated path ("state/x"); groups are created as needed.
  // `shape` must multiply out to data.size(). Element types: double, int64, uint64, uint8.
  template <class T>
  void write(const std::string& name, std::span<const T> data, std::vector<std::uint64_t> shape,
             const std::string& units, const std::string& description) {
    write_raw(name, element_type_of<T>(), data.data(), data.size(), std::move(shape), units,
              description);
  }
  template <class T>
  void write(const std::string& name, const std::vector<T>& data, const std::string& units,
             const std::string& description) {
    write<T>(name, std::span<const T>(data), {data.size()}, units, description);
  }

  // An extra root attribute (covered by content_sha256). Names of the provenance
  // attributes are reserved.
  void attribute(const std::string& name, AttributeValue value);

  // Writes the root attributes and content_sha256, closes the file and renames it to
  // the final name. Returns content_sha256.
  std::string commit();

  const std::filesystem::path& path() const { return final_path_; }

 private:
  void write_raw(const std::string& name, ElementType type, const void* data, std::size_t count,
                 std::vector<std::uint64_t> shape, const std::string& units,
                 const std::string& description);
  void ensure_groups(const std::string& dataset_name);
  void discard() noexcept;

  std::filesystem::path final_path_;
  std::filesystem::path temp_path_;
  Handle file_;
  Handle object_plist_;  // dataset creation properties: no timestamps
  std::set<std::string> groups_;
  std::map<std::string, std::string> dataset_digests_;
  std::map<std::string, AttributeValue> attributes_;
  bool committed_ = false;
};

// Writes a string attribute (fixed-length, NUL-padded) on an HDF5 object.
void write_string_attribute(hid_t object, const std::string& name, const std::string& value);

}  // namespace gsr::artifact
