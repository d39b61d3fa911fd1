// Small RAII wrapper for HDF5 identifiers, and the HDF5 error stack as text.
#pragma once

#include <hdf5.h>

#include <string>
#include <utility>

#include "artifact/content.hpp"

namespace gsr::artifact {

// Owns one hid_t and closes it with the matching H5?close function.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer close) : id_(id), close_(close) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept { *this = std::move(other); }
  Handle& operator=(Handle&& other) noexcept {
    reset();
    id_ = std::exchange(other.id_, H5I_INVALID_HID);
    close_ = other.close_;
    return *this;
  }
  ~Handle() { reset(); }

  void reset() {
    if (id_ >= 0 && close_ != nullptr) close_(id_);
    id_ = H5I_INVALID_HID;
  }
  // Gives up ownership without closing.
  hid_t release() { return std::exchange(id_, H5I_INVALID_HID); }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

// The in-memory HDF5 type of an element type (native little-endian on x86-64).
hid_t memory_type_of(ElementType type);

// Stops HDF5 printing its error stack to stderr: errors become gsr::Error messages.
void silence_hdf5_errors();

// The innermost messages of the current HDF5 error stack, joined ("truncated file: ..."),
// or the system's message when a system call failed ("system error: No space left on
// device").
std::string hdf5_error_text();

// Checks an HDF5 return value (negative = failure); throws gsr::Error::internal with
// `what` and the HDF5 error text.
hid_t checked(hid_t id, const char* what);
herr_t checked_status(herr_t status, const char* what);

}  // namespace gsr::artifact
