// Which keys differ between two versions of a canonical parameter file (the plan's YAML:
// one "key: value" per line, two spaces of indentation per section level), so that the
// plan can say what a workflow edit changed, not only which files it rewrote.
#pragma once

#include <string>
#include <vector>

namespace gsr::pipeline {

// "section.key: old -> new" per key whose value differs, in the order of `after`, then
// the keys only `before` has ("(absent)" stands for a missing side).
std::vector<std::string> key_changes(const std::string& before, const std::string& after);

}  // namespace gsr::pipeline
