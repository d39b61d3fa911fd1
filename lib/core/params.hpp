// Typed parameter structs, read from YAML with validation and written back as canonical
// text.
//
// A parameter section is a plain struct with defaults and one member template
//
//   template <class V> void visit(V& v) {
//     v("count", count, positive());
//     v("mu", mu, at_least(0.0));
//     v.section("contact", contact);
//   }
//
// The same visit() drives both directions: YamlLoader fills the struct from a YAML
// mapping (wrong types, out-of-range values and unknown keys are errors naming the file,
// line, key path, value and what was expected), CanonicalWriter prints it. The canonical
// text lists every field in visit() order, always (also values that are 0 or false),
// with numbers in shortest round-trip form, so it changes only when a value does --
// never when the YAML is reordered or a number is spelled differently (1000, 1e3,
// 1000.0). Its SHA-256 is the stage's parameter hash. The canonical text is itself
// valid YAML and is what the plan writes as a stage's parameter file.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace gsr::params {

// Allowed interval for a number.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;
  bool contains(double x) const;
  std::string describe() const;  // "a number in (0, inf)"
};
inline Range any_number() { return {}; }
inline Range positive() { return {.min = 0.0, .min_open = true}; }
inline Range at_least(double low) { return {.min = low}; }
inline Range between(double low, double high) { return {.min = low, .max = high}; }
inline Range open_between(double low, double high) {
  return {.min = low, .max = high, .min_open = true, .max_open = true};
}

// Allowed values for a string: a fixed list, or (empty list) a safe name: letters,
// digits, '.', '_' and '-' only, so it can become part of a file name or a make target
// without quoting; or (file_path) any file path of printable characters, kept as text.
struct Choices {
  std::vector<std::string> values;
  bool any_path = false;
  bool allows(const std::string& s) const;
  std::string describe() const;
};
inline Choices safe_name() { return {}; }
inline Choices file_path() { return {.values = {}, .any_path = true}; }

class YamlLoader {
 public:
  // `node` is the mapping to read; `path` its key path ("" at the root).
  YamlLoader(YAML::Node node, std::string file, std::string path = "");

  void operator()(std::string_view key, double& value, Range range);
  void operator()(std::string_view key, std::int64_t& value, Range range);
  void operator()(std::string_view key, bool& value);
  void operator()(std::string_view key, std::string& value, const Choices& choices);
  void operator()(std::string_view key, std::vector<double>& value, Range range);
  void operator()(std::string_view key, std::vector<std::string>& value, const Choices& choices);

  template <class Section>
  void section(std::string_view key, Section& value) {
    if (YAML::Node child = child_mapping(key, /*required=*/false)) {
      YamlLoader inner(child, file_, join(key));
      value.visit(inner);
      inner.finish();
    }
  }
  // An optional section: present in the YAML -> filled (from defaults), absent -> empty.
  template <class Section>
  void section(std::string_view key, std::optional<Section>& value) {
    value.reset();
    if (YAML::Node child = child_mapping(key, /*required=*/false)) {
      value.emplace();
      YamlLoader inner(child, file_, join(key));
      value->visit(inner);
      inner.finish();
    }
  }

  // Rejects keys that no visit() asked for (a misspelt key is never silently ignored).
  void finish() const;

 private:
  YAML::Node lookup(std::string_view key) const;
  YAML::Node scalar(std::string_view key, std::string_view what);
  YAML::Node child_mapping(std::string_view key, bool required);
  std::string join(std::string_view key) const;
  std::string where(const YAML::Node& node) const;  // "file:line"

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string, std::less<>> seen_;
};

class CanonicalWriter {
 public:
  void operator()(std::string_view key, const double& value, Range = {});
  void operator()(std::string_view key, const std::int64_t& value, Range = {});
  void operator()(std::string_view key, const bool& value);
  void operator()(std::string_view key, const std::string& value, const Choices& = {});
  void operator()(std::string_view key, const std::vector<double>& value, Range = {});
  void operator()(std::string_view key, const std::vector<std::string>& value, const Choices& = {});

  template <class Section>
  void section(std::string_view key, Section& value) {
    line(key, "");
    indent_ += 2;
    value.visit(*this);
    indent_ -= 2;
  }
  template <class Section>
  void section(std::string_view key, std::optional<Section>& value) {
    if (value) section(key, *value);
  }

  const std::string& text() const { return text_; }

 private:
  void line(std::string_view key, std::string_view value);
  std::string text_;
  int indent_ = 0;
};

// Shortest text that reads back as the same double ("0.5", "1000", "1e-08").
std::string format_number(double value);

// Parses a whole YAML file; a missing file or a syntax error is a bad-input gsr::Error
// naming the file (and line).
YAML::Node load_yaml_file(const std::filesystem::path& file);
YAML::Node load_yaml_text(const std::string& text, const std::string& name);

// Fills `Params` from the root mapping of `root`; `name` is the file name for messages.
template <class Params>
Params from_yaml(const YAML::Node& root, const std::string& name) {
  Params params;
  YamlLoader loader(root, name);
  params.visit(loader);
  loader.finish();
  return params;
}

template <class Params>
Params from_yaml_file(const std::filesystem::path& file) {
  return from_yaml<Params>(load_yaml_file(file), file.string());
}

template <class Params>
std::string canonical_text(Params params) {
  CanonicalWriter writer;
  params.visit(writer);
  return writer.text();
}

}  // namespace gsr::params
