// Writing small text files safely: to a temporary name, then renamed.
#pragma once

#include <filesystem>
#include <string>

namespace gsr {

// Writes `content` to `path` via "<path>.tmp" + rename, but only if the file does not
// already hold exactly that content (so make sees no change). Returns true if written.
bool write_text_if_changed(const std::filesystem::path& path, const std::string& content);

}  // namespace gsr
