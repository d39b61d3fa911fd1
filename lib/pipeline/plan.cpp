#include "pipeline/plan.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "core/files.hpp"
#include "pipeline/key_changes.hpp"

namespace gsr::pipeline {

namespace {

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text.find(',', start);
    items.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

bool parse_count(const std::string& text, std::int64_t& value) {
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos) return false;
  value = std::stoll(text);
  return true;
}

// The items of `all` that `wanted` holds, in the order of `all`.
template <class T, class Same>
std::vector<T> in_order(const std::vector<T>& all, const std::vector<T>& wanted, Same same) {
  std::vector<T> kept;
  for (const T& a : all)
    if (std::any_of(wanted.begin(), wanted.end(), [&](const T& w) { return same(a, w); })) kept.push_back(a);
  return kept;
}

std::vector<std::string> planned_preparations(const Workflow& w, const PlanSubset& s) {
  return s.preparations.empty() ? w.preparations : s.preparations;
}
std::vector<std::string> planned_samples(const Workflow& w, const PlanSubset& s) {
  std::vector<std::string> tags;
  if (s.samples.empty())
    for (std::int64_t k = 1; k <= w.samples; ++k) tags.push_back(sample_tag(k));
  for (std::int64_t k : s.samples) tags.push_back(sample_tag(k));
  return tags;
}
std::vector<std::string> planned_directions(const Workflow& w, const PlanSubset& s) {
  std::vector<std::string> tags;
  for (double d : s.directions_deg.empty() ? w.load_directions_deg : s.directions_deg) tags.push_back(direction_tag(d));
  return tags;
}

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& i : items) text.append(" ").append(i);
  return text;
}

}  // namespace

PlanSubset parse_subset(const Workflow& w, const std::string& samples, const std::string& preparations,
                        const std::string& directions) {
  PlanSubset subset;
  const std::string of_workflow = " of workflow " + w.name;
  if (!samples.empty()) {
    const std::string range = "a count from 1 to " + std::to_string(w.samples) + " or a list like 1,3,5-8 of samples 1 to " +
                              std::to_string(w.samples) + of_workflow;
    const auto refuse = [&](const std::string& message) {
      return Error::input(message, {.key = "--samples", .value = samples, .expected = range});
    };
    std::vector<bool> chosen(static_cast<std::size_t>(w.samples) + 1, false);
    std::int64_t count = 0;
    if (parse_count(samples, count)) {  // a count: the first `count` samples
      if (count < 1 || count > w.samples) throw refuse("sample count out of range");
      for (std::int64_t k = 1; k <= count; ++k) chosen[static_cast<std::size_t>(k)] = true;
    } else {
      for (const std::string& item : split_commas(samples)) {
        const std::size_t dash = item.find('-');
        std::int64_t first = 0, last = 0;
        if (!parse_count(item.substr(0, dash), first) ||
            !parse_count(dash == std::string::npos ? item.substr(0, dash) : item.substr(dash + 1), last) || first > last)
          throw refuse("not a sample list");
        if (first < 1 || last > w.samples) throw refuse("sample out of range");
        for (std::int64_t k = first; k <= last; ++k) chosen[static_cast<std::size_t>(k)] = true;
      }
    }
    for (std::int64_t k = 1; k <= w.samples; ++k)
      if (chosen[static_cast<std::size_t>(k)]) subset.samples.push_back(k);
  }
  if (!preparations.empty()) {
    const std::vector<std::string> wanted = split_commas(preparations);
    for (const std::string& p : wanted)
      if (std::find(w.preparations.begin(), w.preparations.end(), p) == w.preparations.end())
        throw Error::input("not a preparation" + of_workflow,
                           {.key = "--preparations", .value = p, .expected = "a list of" + joined(w.preparations)});
    subset.preparations = in_order(w.preparations, wanted, [](const auto& a, const auto& b) { return a == b; });
  }
  if (!directions.empty()) {
    std::string expected = "a list of its load directions (degrees):";
    for (double d : w.load_directions_deg) expected += " " + params::format_number(d);
    std::vector<double> wanted;
    for (const std::string& item : split_commas(directions)) {
      double d = 0;
      const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), d);
      if (item.empty() || error != std::errc{} || end != item.data() + item.size() ||
          std::none_of(w.load_directions_deg.begin(), w.load_directions_deg.end(),
                       [&](double l) { return direction_tag(l) == direction_tag(d); }))
        throw Error::input("not a load direction" + of_workflow, {.key = "--directions", .value = item, .expected = expected});
      wanted.push_back(d);
    }
    subset.directions_deg = in_order(w.load_directions_deg, wanted,
                                     [](double a, double b) { return direction_tag(a) == direction_tag(b); });
  }
  return subset;
}

std::string plan_makefile(const Workflow& w, const PlanSubset& subset) {
  // Appends piece by piece: g++ 12 reports a bogus -Wrestrict on chained concatenation.
  std::string text = "# Written by the plan stage from workflow '";
  text += w.name;
  text += "'; do not edit.\nPLAN_WORKFLOW := ";
  text += w.name;
  text += "\nPLAN_PREPARATIONS :=";
  text += joined(planned_preparations(w, subset));
  text += "\nPLAN_SAMPLES :=";
  text += joined(planned_samples(w, subset));
  text += "\nPLAN_DIRECTIONS :=";
  text += joined(planned_directions(w, subset));
  text += "\nPLAN_SWEEP_DIRECTIONS :=";
  for (double d : sweep_directions(w)) text.append(" ").append(direction_tag(d));
  text += "\n";
  return text;
}

PlanResult write_plan(const Workflow& workflow, const std::filesystem::path& run_dir, const PlanSubset& subset) {
  PlanResult result;
  const auto record = [&](const std::filesystem::path& path, const std::string& content) {
    std::string before;
    if (std::ifstream in{path, std::ios::binary}) {
      std::ostringstream text;
      text << in.rdbuf();
      before = text.str();
    }
    if (!write_text_if_changed(path, content)) {
      result.unchanged.push_back(path);
      return;
    }
    result.written.push_back(path);
    const bool yaml = path.extension() == ".yaml";  // plan.mk is make syntax: no keys to name
    result.changes.push_back(before.empty() || !yaml ? std::vector<std::string>{} : key_changes(before, content));
  };
  const std::filesystem::path folder = run_dir.lexically_normal();
  const std::string run = (folder.has_filename() ? folder : folder.parent_path()).filename().string();
  for (const StageParamFile& file : stage_param_files(workflow, run))
    record(run_dir / "params" / (file.stem + ".yaml"), file.text);
  record(run_dir / "plan.mk", plan_makefile(workflow, subset));
  // The subset record: written with a subset, and rewritten (to the whole workflow) where
  // one exists; a folder only ever planned whole has none, so its files are the goldens'.
  const std::filesystem::path subset_file = run_dir / kSubsetFile;
  if (!subset.empty() || std::filesystem::exists(subset_file)) {
    std::string text = "# Written by the plan stage: what the profiles, fits, tables and report are made of.\n";
    text += "samples:" + joined(planned_samples(workflow, subset)) + "\n";
    text += "preparations:" + joined(planned_preparations(workflow, subset)) + "\n";
    text += "directions:" + joined(planned_directions(workflow, subset)) + "\n";
    record(subset_file, text);
  }
  return result;
}

}  // namespace gsr::pipeline
