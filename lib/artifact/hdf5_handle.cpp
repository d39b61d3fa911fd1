#include "artifact/hdf5_handle.hpp"

#include <vector>

#include "core/error.hpp"

namespace gsr::artifact {

hid_t memory_type_of(ElementType type) {
  switch (type) {
    case ElementType::f64: return H5T_NATIVE_DOUBLE;
    case ElementType::i64: return H5T_NATIVE_INT64;
    case ElementType::u64: return H5T_NATIVE_UINT64;
    case ElementType::u8: return H5T_NATIVE_UINT8;
  }
  return H5T_NATIVE_DOUBLE;
}

void silence_hdf5_errors() {
  // No library shutdown at exit (it must be said before the first HDF5 call): after a
  // failed write (a full disk) libhdf5 1.10 keeps the file open, and its shutdown tries to
  // flush and close it again and crashes. A file still open at exit is never an artifact:
  // artifacts appear only by the rename after a successful close.
  static const bool no_shutdown = [] { return H5dont_atexit() >= 0; }();
  (void)no_shutdown;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

std::string hdf5_error_text() {
  std::vector<std::string> messages;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_DOWNWARD,
      [](unsigned, const H5E_error2_t* entry, void* data) -> herr_t {
        auto* out = static_cast<std::vector<std::string>*>(data);
        if (entry->desc != nullptr && *entry->desc != '\0') out->emplace_back(entry->desc);
        return 0;
      },
      &messages);
  H5Eclear2(H5E_DEFAULT);
  // A failed system call (a full disk, a lost mount) is reported by its own message, not
  // by the dozen layers of HDF5 it went through (with a time stamp and buffer addresses).
  for (const auto& m : messages) {
    const std::string key = "error message = '";
    const auto at = m.find(key);
    if (at == std::string::npos) continue;
    const auto end = m.find('\'', at + key.size());
    if (end != std::string::npos) return "system error: " + m.substr(at + key.size(), end - at - key.size());
  }
  std::string text;
  for (const auto& m : messages) {
    if (text.find(m) != std::string::npos) continue;
    if (!text.empty()) text += "; ";
    text += m;
  }
  return text.empty() ? "no HDF5 detail" : text;
}

hid_t checked(hid_t id, const char* what) {
  if (id < 0) throw Error::internal(std::string(what) + " failed: " + hdf5_error_text());
  return id;
}

herr_t checked_status(herr_t status, const char* what) {
  if (status < 0) throw Error::internal(std::string(what) + " failed: " + hdf5_error_text());
  return status;
}

}  // namespace gsr::artifact
