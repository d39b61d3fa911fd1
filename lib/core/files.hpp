// Writing small text files safely: to a temporary name, then renamed.
#pragma once

#include <filesystem>
#include <string>

namespace gsr {

// Writes `content` to `path` via "<path>.tmp" + rename (the file gets a new time stamp
// even when its content is the same: for a make target, which must be newer than its
// inputs once made).
void write_text(const std::filesystem::path& path, const std::string& content);

// The same, but only if the file does not already hold exactly that content (so make sees
// no change: the plan's parameter files). Returns true if written.
bool write_text_if_changed(const std::filesystem::path& path, const std::string& content);

}  // namespace gsr
