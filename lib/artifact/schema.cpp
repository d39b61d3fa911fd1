#include "artifact/schema.hpp"

#include <cmath>
#include <map>
#include <string>
#include <variant>

#include "artifact/reader.hpp"
#include "core/error.hpp"
#include "core/params.hpp"

namespace gsr::artifact {
namespace {

constexpr double kMaxDampingRatio = 10.0;  // as core/workflow.hpp's contact.damping_ratio

const char* expected_text(Bound b) {
  switch (b) {
    case Bound::any: return "any value";
    case Bound::finite: return "a finite number";
    case Bound::positive: return "a finite number > 0";
    case Bound::nonnegative: return "a finite number >= 0";
    case Bound::fraction: return "a finite number in (0, 1]";
    case Bound::poisson: return "a Poisson ratio in [-1, 0.5]";
    case Bound::poisson_2d: return "a 2D Poisson ratio in [-1, 1]";
    case Bound::angle: return "an angle in [-180, 180] degrees";
    case Bound::flag: return "0 or 1";
    case Bound::count: return "an integer >= 1";
    case Bound::damping_ratio: return "a damping ratio in [0, 10]";
  }
  return "";
}

bool holds(Bound b, double v) {
  switch (b) {
    case Bound::any: return true;
    case Bound::finite: return std::isfinite(v);
    case Bound::positive: return std::isfinite(v) && v > 0.0;
    case Bound::nonnegative: return std::isfinite(v) && v >= 0.0;
    case Bound::fraction: return std::isfinite(v) && v > 0.0 && v <= 1.0;
    case Bound::poisson: return std::isfinite(v) && v >= -1.0 && v <= 0.5;
    case Bound::poisson_2d: return std::isfinite(v) && v >= -1.0 && v <= 1.0;
    case Bound::angle: return std::isfinite(v) && v >= -180.0 && v <= 180.0;
    case Bound::flag: return v == 0.0 || v == 1.0;
    case Bound::count: return v >= 1.0;
    case Bound::damping_ratio: return std::isfinite(v) && v >= 0.0 && v <= kMaxDampingRatio;
  }
  return false;
}

// A load direction's tag as core/workflow.cpp writes it: "45deg", "m15deg", "22.5deg".
// No '/' and no leading '.', so a tag never walks out of a folder.
bool is_direction_tag(std::string_view s) {
  if (!s.ends_with("deg")) return false;
  s.remove_suffix(3);
  if (s.starts_with('m')) s.remove_prefix(1);
  if (s.empty() || !(s.front() >= '0' && s.front() <= '9')) return false;
  for (char c : s)
    if (!((c >= '0' && c <= '9') || c == '.' || c == 'e' || c == '-' || c == '+')) return false;
  return true;
}

// One path segment; the pattern holds at most one placeholder, with literal text on
// either side ("errors_{dir}", "nu_{vertical|joint}_se_curvature").
bool segment_matches(std::string_view pattern, std::string_view name) {
  const std::size_t open = pattern.find('{'), close = pattern.find('}');
  if (open == std::string_view::npos || close == std::string_view::npos || close < open) return pattern == name;
  const std::string_view prefix = pattern.substr(0, open), suffix = pattern.substr(close + 1);
  const std::string_view token = pattern.substr(open + 1, close - open - 1);
  if (name.size() < prefix.size() + suffix.size() || !name.starts_with(prefix) || !name.ends_with(suffix)) return false;
  const std::string_view middle = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (token == "dir") return is_direction_tag(middle);
  for (std::size_t start = 0;;) {
    const std::size_t bar = token.find('|', start);
    if (token.substr(start, bar == std::string_view::npos ? bar : bar - start) == middle) return true;
    if (bar == std::string_view::npos) return false;
    start = bar + 1;
  }
}

// Every name a pattern stands for when all its placeholders are closed lists; none when
// one is "{dir}" (any direction: nothing in particular is required).
std::vector<std::string> expansions(std::string_view pattern) {
  const std::size_t open = pattern.find('{'), close = pattern.find('}', open);
  if (open == std::string_view::npos || close == std::string_view::npos) return {std::string(pattern)};
  const std::string_view token = pattern.substr(open + 1, close - open - 1);
  if (token == "dir") return {};
  std::vector<std::string> out;
  for (std::size_t start = 0;;) {
    const std::size_t bar = token.find('|', start);
    const std::string_view word = token.substr(start, bar == std::string_view::npos ? bar : bar - start);
    for (std::string& rest : expansions(pattern.substr(close + 1)))
      out.push_back(std::string(pattern.substr(0, open)) + std::string(word) + rest);
    if (bar == std::string_view::npos) return out;
    start = bar + 1;
  }
}

std::string shape_text(const std::vector<std::uint64_t>& shape) {
  std::string s = "{";
  for (std::size_t k = 0; k < shape.size(); ++k) s += (k ? ", " : "") + std::to_string(shape[k]);
  return s + "}";
}

class Checker {
 public:
  Checker(const ArtifactReader& a, const Schema& s) : a_(a), s_(s) {}

  void run() {
    // Attributes first: the counts they carry set sizes the datasets must then agree on.
    for (const auto& [name, value] : a_.attributes()) check_attribute(name, value);
    for (const AttributeRule& r : s_.attributes)
      for (const std::string& name : r.required ? expansions(r.name) : std::vector<std::string>{})
        if (!a_.attributes().contains(name))
          fail("missing root attribute", "attribute '" + name + "'", "", "present (schema of " + format() + ")");
    const std::vector<std::string> names = a_.dataset_names();
    std::vector<std::pair<const DatasetRule*, std::string>> matched;
    for (const std::string& name : names) {
      const DatasetRule* rule = nullptr;
      for (const DatasetRule& r : s_.datasets)
        if (name_matches(r.name, name)) {
          rule = &r;
          break;
        }
      if (!rule) fail("dataset not in the schema", "dataset '" + name + "'", "", "none (schema of " + format() + ")");
      check_shape(*rule, name);
      matched.emplace_back(rule, name);
    }
    for (const DatasetRule& r : s_.datasets)
      for (const std::string& name : r.required && !in_variable_group(r) ? expansions(r.name) : std::vector<std::string>{})
        if (!a_.has(name)) fail("missing dataset", "dataset '" + name + "'", "", "present (schema of " + format() + ")");
    check_groups_complete(names);
    // Values last, once every size is known.
    for (const auto& [rule, name] : matched) check_values(*rule, name);
    for (const auto& [name, value] : a_.attributes()) check_attribute_index(name, value);
    if (s_.relations) s_.relations(a_);
  }

 private:
  std::string format() const { return std::string(s_.format); }

  [[noreturn]] void fail(const std::string& what, const std::string& key, const std::string& value,
                         const std::string& expected) const {
    throw Error::input(what, {.file = a_.path().string(), .key = key, .value = value, .expected = expected});
  }

  const AttributeRule* attribute_rule(const std::string& name) const {
    for (const AttributeRule& r : s_.attributes)
      if (segment_matches(r.name, name)) return &r;
    return nullptr;
  }

  void bind(std::string_view size, std::uint64_t n, const std::string& key) {
    const auto [it, inserted] = sizes_.emplace(std::string(size), n);
    if (!inserted && it->second != n)
      fail("extents that do not agree", key, std::to_string(n),
           std::to_string(it->second) + " (the size '" + std::string(size) + "' set by " + set_by_[it->first] + ")");
    if (inserted) set_by_[it->first] = key;
  }

  void check_attribute(const std::string& name, const AttributeValue& value) {
    const AttributeRule* r = attribute_rule(name);
    const std::string key = "attribute '" + name + "'";
    if (!r) fail("root attribute not in the schema", key, "", "none (schema of " + format() + ")");
    double v = 0.0;
    bool type_ok = false;
    switch (r->type) {
      case AttributeType::text: type_ok = std::holds_alternative<std::string>(value); break;
      case AttributeType::f64:
        if (const double* d = std::get_if<double>(&value)) v = *d, type_ok = true;
        break;
      case AttributeType::i64:
        if (const std::int64_t* i = std::get_if<std::int64_t>(&value)) v = static_cast<double>(*i), type_ok = true;
        break;
      case AttributeType::u64:
        if (const std::uint64_t* u = std::get_if<std::uint64_t>(&value)) v = static_cast<double>(*u), type_ok = true;
        break;
    }
    static const char* const kTypeNames[] = {"text", "a floating-point number", "a signed integer",
                                             "an unsigned integer"};
    if (!type_ok) fail("root attribute of another type", key, "", kTypeNames[static_cast<int>(r->type)]);
    if (r->type == AttributeType::text) return;
    if (!holds(r->bound, v) && !(r->nan_allowed && std::isnan(v)))
      fail("value out of range", key, params::format_number(v), expected_text(r->bound));
    if (!r->equals_size.empty()) {
      const std::uint64_t n = std::holds_alternative<std::uint64_t>(value) ? std::get<std::uint64_t>(value)
                                                                         : static_cast<std::uint64_t>(v);
      bind(r->equals_size, n, key);
    }
  }

  void check_attribute_index(const std::string& name, const AttributeValue& value) {
    const AttributeRule* r = attribute_rule(name);
    if (!r || r->below.empty()) return;
    const auto it = sizes_.find(std::string(r->below));
    if (it == sizes_.end()) return;
    const std::uint64_t* u = std::get_if<std::uint64_t>(&value);
    if (u && *u >= it->second)
      fail("index out of range", "attribute '" + name + "'", std::to_string(*u),
           "below " + std::to_string(it->second) + " (the size '" + std::string(r->below) + "')");
  }

  // Is the rule's group a pattern ("curves/joint/{dir}", "scan/{vertical|joint}")?
  static bool in_variable_group(const DatasetRule& r) {
    const std::size_t slash = r.name.rfind('/');
    return slash != std::string_view::npos && r.name.substr(0, slash).find('{') != std::string_view::npos;
  }

  // A required rule in a variable group is required in every such group the file has,
  // and only there: a curve, a peak set or a scan comes whole or not at all.
  void check_groups_complete(const std::vector<std::string>& names) {
    for (const DatasetRule& r : s_.datasets) {
      if (!r.required || !in_variable_group(r)) continue;
      const std::string_view pattern = r.name;
      const std::size_t slash = pattern.rfind('/');
      const std::string_view group = pattern.substr(0, slash), leaf = pattern.substr(slash + 1);
      for (const std::string& name : names) {
        const std::size_t cut = name.rfind('/');
        if (cut == std::string::npos || !name_matches(group, std::string_view(name).substr(0, cut))) continue;
        for (const std::string& sibling : expansions(leaf)) {
          const std::string wanted = name.substr(0, cut + 1) + sibling;
          if (!a_.has(wanted))
            fail("an incomplete group", "dataset '" + wanted + "'", "missing",
                 "present beside dataset '" + name + "' (schema of " + format() + ")");
        }
      }
    }
  }

  void check_shape(const DatasetRule& r, const std::string& name) {
    const DatasetInfo& info = a_.info(name);
    const std::string key = "dataset '" + name + "'";
    if (info.type != r.type)
      fail("dataset of another element type", key, element_type_name(info.type), element_type_name(r.type));
    if (info.shape.size() != r.shape.size())
      fail("dataset of another rank", key, shape_text(info.shape),
           std::to_string(r.shape.size()) + " dimension" + (r.shape.size() == 1 ? "" : "s"));
    for (std::size_t k = 0; k < r.shape.size(); ++k) {
      const Extent& e = r.shape[k];
      const std::uint64_t n = info.shape[k];
      if (e.size.empty()) {
        if (n != e.factor)
          fail("dataset of another extent", key, shape_text(info.shape),
               "extent " + std::to_string(e.factor) + " in dimension " + std::to_string(k + 1));
        continue;
      }
      if (n % e.factor != 0)
        fail("dataset of another extent", key, shape_text(info.shape),
             "a multiple of " + std::to_string(e.factor) + " in dimension " + std::to_string(k + 1));
      bind(e.size, n / e.factor, key);
    }
  }

  void check_values(const DatasetRule& r, const std::string& name) {
    const std::string key = "dataset '" + name + "'";
    auto check = [&](std::size_t k, double v, double previous) {
      if (!holds(r.bound, v) && !(r.nan_allowed && std::isnan(v)))
        fail("value out of range", key + " element " + std::to_string(k), params::format_number(v),
             expected_text(r.bound));
      if (r.increasing && k > 0 && !(v > previous))
        fail("grid not increasing", key + " element " + std::to_string(k), params::format_number(v),
             "greater than element " + std::to_string(k - 1) + " (" + params::format_number(previous) + ")");
    };
    switch (r.type) {
      case ElementType::f64: {
        const auto values = a_.doubles(name);
        for (std::size_t k = 0; k < values.size(); ++k) check(k, values[k], k ? values[k - 1] : 0.0);
        return;
      }
      case ElementType::u8: {
        const auto values = a_.uint8s(name);
        for (std::size_t k = 0; k < values.size(); ++k) check(k, values[k], k ? values[k - 1] : 0.0);
        return;
      }
      case ElementType::i64: {
        const auto values = a_.int64s(name);
        for (std::size_t k = 0; k < values.size(); ++k)
          check(k, static_cast<double>(values[k]), k ? static_cast<double>(values[k - 1]) : 0.0);
        return;
      }
      case ElementType::u64: {
        const auto values = a_.uint64s(name);
        const auto size = r.below.empty() ? sizes_.end() : sizes_.find(std::string(r.below));
        for (std::size_t k = 0; k < values.size(); ++k) {
          check(k, static_cast<double>(values[k]), k ? static_cast<double>(values[k - 1]) : 0.0);
          if (size != sizes_.end() && values[k] >= size->second)
            fail("index out of range", key + " element " + std::to_string(k), std::to_string(values[k]),
                 "below " + std::to_string(size->second) + " (the size '" + std::string(r.below) + "')");
        }
        return;
      }
    }
  }

  const ArtifactReader& a_;
  const Schema& s_;
  std::map<std::string, std::uint64_t> sizes_;
  std::map<std::string, std::string> set_by_;
};

}  // namespace

bool name_matches(std::string_view pattern, std::string_view name) {
  for (;;) {
    const std::size_t p = pattern.find('/'), n = name.find('/');
    if (!segment_matches(pattern.substr(0, p), name.substr(0, n))) return false;
    if (p == std::string_view::npos || n == std::string_view::npos) return p == n;
    pattern.remove_prefix(p + 1);
    name.remove_prefix(n + 1);
  }
}

void check_schema(const ArtifactReader& artifact, const Schema& schema) { Checker(artifact, schema).run(); }

}  // namespace gsr::artifact
