#include "pipeline/key_changes.hpp"

#include <map>
#include <sstream>
#include <utility>

namespace gsr::pipeline {
namespace {

// (dotted key path, value) of every line with a value, in file order.
std::vector<std::pair<std::string, std::string>> flat(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::vector<std::string> path;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    const std::size_t indent = line.find_first_not_of(' ');
    if (indent == std::string::npos || line[indent] == '#') continue;
    const std::size_t colon = line.find(':', indent);
    if (colon == std::string::npos) continue;
    const std::size_t level = indent / 2;
    path.resize(level);
    path.push_back(line.substr(indent, colon - indent));
    std::string value = line.substr(colon + 1);
    if (!value.empty() && value[0] == ' ') value.erase(0, 1);
    if (value.empty()) continue;  // a section
    std::string key = path[0];
    for (std::size_t k = 1; k < path.size(); ++k) key += "." + path[k];
    out.emplace_back(key, value);
  }
  return out;
}

}  // namespace

std::vector<std::string> key_changes(const std::string& before, const std::string& after) {
  const auto old_pairs = flat(before), new_pairs = flat(after);
  std::map<std::string, std::string> old_values(old_pairs.begin(), old_pairs.end());
  std::map<std::string, std::string> new_values(new_pairs.begin(), new_pairs.end());
  std::vector<std::string> changes;
  for (const auto& [key, value] : new_pairs) {
    const auto it = old_values.find(key);
    const std::string was = it == old_values.end() ? "(absent)" : it->second;
    if (was != value) changes.push_back(key + ": " + was + " -> " + value);
  }
  for (const auto& [key, value] : old_pairs)
    if (!new_values.contains(key)) changes.push_back(key + ": " + value + " -> (absent)");
  return changes;
}

}  // namespace gsr::pipeline
