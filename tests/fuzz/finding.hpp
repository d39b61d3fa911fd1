// What a fuzz target reports: a finding aborts with its description (libFuzzer keeps the
// input), and a reader's outcome is judged the same way by every target.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <functional>
#include <string>

#include "core/error.hpp"

namespace gsr::fuzz {

[[noreturn]] inline void finding(const std::string& target, const std::string& what) {
  std::fprintf(stderr, "FINDING (%s): %s\n", target.c_str(), what.c_str());
  std::abort();
}

// Runs `read` on the input in `file`: it must return, or refuse with a bad-input
// gsr::Error that names `file`; anything else is a finding.
inline void expect_accepted_or_refused(const std::string& target, const std::filesystem::path& file,
                                       const std::function<void()>& read) {
  try {
    read();
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::bad_input) finding(target, "an internal error on bad input: " + std::string(e.what()));
    if (e.context().file.find(file.string()) != 0)
      finding(target, "a refusal that does not name the file: " + std::string(e.what()));
  } catch (const std::exception& e) {
    finding(target, "an exception that is not a refusal: " + std::string(e.what()));
  }
}

}  // namespace gsr::fuzz
