#include "core/params.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "core/error.hpp"

namespace gsr::params {
namespace {

// Levenshtein distance, for "did you mean" on unknown keys.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

bool is_quoted(const YAML::Node& node) { return node.Tag() == "!"; }

std::string quote(const std::string& s);

// The scalar as the user wrote it, quotes included, for messages.
std::string shown(const YAML::Node& node) {
  return is_quoted(node) ? quote(node.Scalar()) : node.Scalar();
}

std::optional<double> parse_double(const std::string& text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<std::int64_t> parse_integer(const std::string& text) {
  std::int64_t value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec == std::errc() && ptr == end) return value;
  // Also accept an exactly integral number written as 1e6 or 2000.0.
  if (auto d = parse_double(text); d && std::floor(*d) == *d && std::fabs(*d) < 0x1p62)
    return static_cast<std::int64_t>(*d);
  return std::nullopt;
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

bool Range::contains(double x) const {
  const bool above = min_open ? x > min : x >= min;
  const bool below = max_open ? x < max : x <= max;
  return above && below;
}

std::string Range::describe() const {
  const auto bound = [](double b) {
    return std::isinf(b) ? std::string(b < 0 ? "-inf" : "inf") : format_number(b);
  };
  return "a number in " + std::string(min_open || std::isinf(min) ? "(" : "[") + bound(min) +
         ", " + bound(max) + (max_open || std::isinf(max) ? ")" : "]");
}

bool Choices::allows(const std::string& s) const {
  if (any_path)
    return !s.empty() && std::none_of(s.begin(), s.end(), [](char c) { return std::iscntrl(static_cast<unsigned char>(c)); });
  if (values.empty()) {
    if (s.empty()) return false;
    for (char c : s)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'))
        return false;
    return true;
  }
  return std::find(values.begin(), values.end(), s) != values.end();
}

std::string Choices::describe() const {
  if (any_path) return "a file path";
  if (values.empty()) return "a name of letters, digits, '.', '_' or '-'";
  std::string text = "one of";
  for (std::size_t i = 0; i < values.size(); ++i) text += (i ? ", " : " ") + values[i];
  return text;
}

YamlLoader::YamlLoader(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap() && !node_.IsNull())
    throw Error::input("expected a mapping of keys to values",
                       {.file = where(node_), .key = path_.empty() ? "(top level)" : path_});
}

std::string YamlLoader::join(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

std::string YamlLoader::where(const YAML::Node& node) const {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? file_ : file_ + ":" + std::to_string(mark.line + 1);
}

YAML::Node YamlLoader::lookup(std::string_view key) const {
  // Through a const node: yaml-cpp's non-const operator[] would insert the key.
  const YAML::Node& node = node_;
  if (!node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  return node[std::string(key)];
}

YAML::Node YamlLoader::scalar(std::string_view key, std::string_view what) {
  seen_.emplace(key);
  YAML::Node child = lookup(key);
  if (child && !child.IsScalar())
    throw Error::input("wrong type", {.file = where(child), .key = join(key),
                                      .value = child.IsMap() ? "a mapping" : "a list",
                                      .expected = std::string(what)});
  return child;
}

YAML::Node YamlLoader::child_mapping(std::string_view key, bool required) {
  seen_.emplace(key);
  YAML::Node child = lookup(key);
  if (!child.IsDefined()) {
    if (required) throw Error::input("missing section", {.file = file_, .key = join(key)});
    return child;
  }
  if (child.IsNull()) return YAML::Node(YAML::NodeType::Map);  // "key:" with nothing below
  if (!child.IsMap())
    throw Error::input("wrong type", {.file = where(child), .key = join(key),
                                      .value = child.IsSequence() ? "a list" : child.Scalar(),
                                      .expected = "a mapping (a section of keys)"});
  return child;
}

void YamlLoader::operator()(std::string_view key, double& value, Range range) {
  YAML::Node n = scalar(key, range.describe());
  if (!n) return;
  auto parsed = is_quoted(n) ? std::nullopt : parse_double(n.Scalar());
  if (!parsed)
    throw Error::input("not a number",
                       {.file = where(n), .key = join(key), .value = shown(n), .expected = range.describe()});
  if (!range.contains(*parsed))
    throw Error::input("value out of range",
                       {.file = where(n), .key = join(key), .value = shown(n), .expected = range.describe()});
  value = *parsed;
}

void YamlLoader::operator()(std::string_view key, std::int64_t& value, Range range) {
  const std::string expected = "an integer, " + range.describe();
  YAML::Node n = scalar(key, expected);
  if (!n) return;
  auto parsed = is_quoted(n) ? std::nullopt : parse_integer(n.Scalar());
  if (!parsed)
    throw Error::input("not an integer",
                       {.file = where(n), .key = join(key), .value = shown(n), .expected = expected});
  if (!range.contains(static_cast<double>(*parsed)))
    throw Error::input("value out of range",
                       {.file = where(n), .key = join(key), .value = shown(n), .expected = expected});
  value = *parsed;
}

void YamlLoader::operator()(std::string_view key, bool& value) {
  YAML::Node n = scalar(key, "true or false");
  if (!n) return;
  const std::string& s = n.Scalar();
  if (!is_quoted(n) && (s == "true" || s == "True")) {
    value = true;
  } else if (!is_quoted(n) && (s == "false" || s == "False")) {
    value = false;
  } else {
    throw Error::input("not a boolean",
                       {.file = where(n), .key = join(key), .value = shown(n), .expected = "true or false"});
  }
}

void YamlLoader::operator()(std::string_view key, std::string& value, const Choices& choices) {
  YAML::Node n = scalar(key, choices.describe());
  if (!n) return;
  if (!choices.allows(n.Scalar()))
    throw Error::input("value not allowed", {.file = where(n), .key = join(key),
                                             .value = quote(n.Scalar()), .expected = choices.describe()});
  value = n.Scalar();
}

void YamlLoader::operator()(std::string_view key, std::vector<double>& value, Range range) {
  seen_.emplace(key);
  YAML::Node n = lookup(key);
  if (!n) return;
  const std::string expected = "a non-empty list of numbers, each " + range.describe();
  if (!n.IsSequence() || n.size() == 0)
    throw Error::input("wrong type", {.file = where(n), .key = join(key), .expected = expected});
  std::vector<double> parsed;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node item = n[i];
    const std::string item_key = join(key) + "[" + std::to_string(i) + "]";
    auto d = item.IsScalar() && !is_quoted(item) ? parse_double(item.Scalar()) : std::nullopt;
    if (!d || !range.contains(*d))
      throw Error::input(d ? "value out of range" : "not a number",
                         {.file = where(item), .key = item_key,
                          .value = item.IsScalar() ? item.Scalar() : "a collection",
                          .expected = range.describe()});
    parsed.push_back(*d);
  }
  value = std::move(parsed);
}

void YamlLoader::operator()(std::string_view key, std::vector<std::string>& value,
                            const Choices& choices) {
  seen_.emplace(key);
  YAML::Node n = lookup(key);
  if (!n) return;
  const std::string expected = "a non-empty list, each " + choices.describe();
  if (!n.IsSequence() || n.size() == 0)
    throw Error::input("wrong type", {.file = where(n), .key = join(key), .expected = expected});
  std::vector<std::string> parsed;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node item = n[i];
    const std::string item_key = join(key) + "[" + std::to_string(i) + "]";
    if (!item.IsScalar() || !choices.allows(item.Scalar()))
      throw Error::input("value not allowed",
                         {.file = where(item), .key = item_key,
                          .value = item.IsScalar() ? quote(item.Scalar()) : "a collection",
                          .expected = choices.describe()});
    if (std::find(parsed.begin(), parsed.end(), item.Scalar()) != parsed.end())
      throw Error::input("duplicate entry", {.file = where(item), .key = item_key,
                                             .value = quote(item.Scalar()), .expected = "distinct entries"});
    parsed.push_back(item.Scalar());
  }
  value = std::move(parsed);
}

void YamlLoader::finish() const {
  if (!node_.IsMap()) return;
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (seen_.contains(key)) continue;
    std::string expected = "one of";
    std::string best;
    std::size_t best_distance = 3;  // suggest only close matches
    for (const auto& known : seen_) {
      expected += (expected.size() > 6 ? ", " : " ") + known;
      // Close spelling, or one name a prefix of the other ("mu_typo" -> "mu").
      std::size_t d = edit_distance(key, known);
      if (key.starts_with(known) || known.starts_with(key)) d = std::min<std::size_t>(d, 2);
      if (d < best_distance) {
        best_distance = d;
        best = known;
      }
    }
    if (!best.empty()) expected += "; did you mean '" + best + "'?";
    throw Error::input("unknown key", {.file = where(entry.first), .key = join(key), .expected = expected});
  }
}

void CanonicalWriter::line(std::string_view key, std::string_view value) {
  text_.append(static_cast<std::size_t>(indent_), ' ');
  text_ += key;
  text_ += ':';
  if (!value.empty()) {
    text_ += ' ';
    text_ += value;
  }
  text_ += '\n';
}

void CanonicalWriter::operator()(std::string_view key, const double& value, Range) {
  line(key, format_number(value));
}
void CanonicalWriter::operator()(std::string_view key, const std::int64_t& value, Range) {
  line(key, std::to_string(value));
}
void CanonicalWriter::operator()(std::string_view key, const bool& value) {
  line(key, value ? "true" : "false");
}
// An empty string is an absent key: a string read from a file is never empty.
void CanonicalWriter::operator()(std::string_view key, const std::string& value, const Choices&) {
  if (value.empty()) return;
  line(key, quote(value));
}
// An empty list is an absent key: a list read from a file is never empty.
void CanonicalWriter::operator()(std::string_view key, const std::vector<double>& value, Range) {
  if (value.empty()) return;
  std::string list = "[";
  for (std::size_t i = 0; i < value.size(); ++i) list += (i ? ", " : "") + format_number(value[i]);
  line(key, list + "]");
}
void CanonicalWriter::operator()(std::string_view key, const std::vector<std::string>& value,
                                 const Choices&) {
  if (value.empty()) return;
  std::string list = "[";
  for (std::size_t i = 0; i < value.size(); ++i) list += (i ? ", " : "") + quote(value[i]);
  line(key, list + "]");
}

std::string format_number(double value) {
  char buffer[64];
  auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec != std::errc()) throw Error::internal("cannot format a number");
  return std::string(buffer, ptr);
}

YAML::Node load_yaml_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw Error::input("a directory, not a file", {.file = file.string(), .expected = "a YAML file"});
  std::ifstream in(file);
  if (!in)
    throw Error::input("cannot open file", {.file = file.string(), .expected = "a readable YAML file"});
  std::stringstream content;
  content << in.rdbuf();
  return load_yaml_text(content.str(), file.string());
}

namespace {

std::string at_line(const std::string& name, const YAML::Mark& mark) {
  return mark.is_null() ? name : name + ":" + std::to_string(mark.line + 1);
}

// yaml-cpp keeps every pair of a mapping but looks keys up by their first occurrence,
// so a repeated key (or a whole repeated section) would be ignored without a word.
void refuse_duplicate_keys(const YAML::Node& node, const std::string& name, const std::string& path) {
  if (node.IsSequence())
    for (std::size_t i = 0; i < node.size(); ++i)
      refuse_duplicate_keys(node[i], name, path + "[" + std::to_string(i) + "]");
  if (!node.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& pair : node) {
    const std::string key = pair.first.IsScalar() ? pair.first.Scalar() : "?";
    const std::string key_path = path.empty() ? key : path + "." + key;
    if (!seen.insert(key).second)
      throw Error::input("duplicate key (a key may appear once in its section)",
                         {.file = at_line(name, pair.first.Mark()), .key = key_path});
    refuse_duplicate_keys(pair.second, name, key_path);
  }
}

// Reads the text as a stream of parser events, before any node is built: anchors and
// aliases are refused (the pipeline's files have none, and an alias can make a node graph
// that refers to itself or expands exponentially), and so is nesting deeper than any
// parameter file needs. Linear in the text, no recursion.
class StructureGuard : public YAML::EventHandler {
 public:
  explicit StructureGuard(const std::string& name) : name_(name) {}
  void OnDocumentStart(const YAML::Mark& mark) override {
    document_mark = mark;
    at_document_start_ = true;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { node(mark, anchor); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { refuse(mark, "an alias (*name)"); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string&) override {
    node(mark, anchor);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnMapEnd() override { --depth_; }

 private:
  static constexpr int kMaxDepth = 16;  // a workflow file nests 3 levels
  void node(const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (at_document_start_) document_mark = mark;  // a document is where its first node is
    at_document_start_ = false;
    if (anchor != YAML::NullAnchor) refuse(mark, "an anchor (&name)");
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor) {
    node(mark, anchor);
    if (++depth_ > kMaxDepth)
      throw Error::input("YAML nested too deeply", {.file = at_line(name_, mark), .value = std::to_string(depth_) + " levels",
                                                    .expected = "at most " + std::to_string(kMaxDepth)});
  }
  [[noreturn]] void refuse(const YAML::Mark& mark, const std::string& what) const {
    throw Error::input("YAML " + what + " (anchors and aliases are not accepted: write each value out)",
                       {.file = at_line(name_, mark), .expected = "plain keys and values"});
  }
  const std::string& name_;
  int depth_ = 0;
  bool at_document_start_ = false;

 public:
  YAML::Mark document_mark;  // where the last document began
};

}  // namespace

YAML::Node load_yaml_text(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    StructureGuard guard(name);
    // Stopped at the second document: yaml-cpp 0.7 reads a stray ',' at the top level as
    // an endless stream of empty documents (later releases stop), so the loop must not
    // wait for the stream's end, and LoadAll may not run at all.
    for (int documents = 0; parser.HandleNextDocument(guard);)
      if (++documents > 1)
        throw Error::input("more than one YAML document ('---', or a stray ',' at the top level)",
                           {.file = at_line(name, guard.document_mark), .expected = "one document"});
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error::input("malformed YAML: " + e.msg,
                       {.file = e.mark.is_null() ? name
                                                 : name + ":" + std::to_string(e.mark.line + 1) + ":" +
                                                       std::to_string(e.mark.column + 1)});
  }
  if (root.IsNull())
    throw Error::input("empty YAML file", {.file = name, .expected = "a mapping of keys (use {} for all defaults)"});
  if (!root.IsMap())
    throw Error::input("not a mapping of keys", {.file = at_line(name, root.Mark()), .expected = "key: value lines"});
  refuse_duplicate_keys(root, name, "");
  return root;
}

}  // namespace gsr::params
