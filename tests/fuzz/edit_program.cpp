#include "fuzz/edit_program.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <variant>

namespace gsr::fuzz {

namespace {

using test_support::ArtifactCopy;
using test_support::DatasetCopy;
using test_support::Values;
using artifact::AttributeValue;

// A double worth trying: the edge cases first, otherwise raw bits from the input.
double edge_double(ByteStream& in) {
  static const double kEdges[] = {std::numeric_limits<double>::quiet_NaN(),
                                  std::numeric_limits<double>::infinity(),
                                  -std::numeric_limits<double>::infinity(),
                                  0.0, -0.0, 1.0, -1.0, 0.5, 2.0, 1e-300, 1e300, -1e300,
                                  4.9e-324, 9007199254740993.0, 1e19, -1e19, 3.0, 100.0, 1e6};
  const std::uint8_t pick = in.byte();
  if (pick < std::size(kEdges)) return kEdges[pick];
  const std::uint64_t bits = in.u64();
  double d;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

std::int64_t edge_int(ByteStream& in) {
  static const std::int64_t kEdges[] = {0, 1, -1, 2, 3, 4, 100, std::numeric_limits<std::int64_t>::max(),
                                        std::numeric_limits<std::int64_t>::min(), std::int64_t{1} << 31,
                                        std::int64_t{1} << 32, std::int64_t{1} << 53, -(std::int64_t{1} << 40)};
  const std::uint8_t pick = in.byte();
  if (pick < std::size(kEdges)) return kEdges[pick];
  return static_cast<std::int64_t>(in.u64());
}

// A conversion that is defined for every double (NaN and out-of-range values clamp).
template <class T>
T to_element(double v) {
  if constexpr (std::is_same_v<T, double>) {
    return v;
  } else {
    if (std::isnan(v)) return T{0};
    const double lo = static_cast<double>(std::numeric_limits<T>::lowest());
    const double hi = static_cast<double>(std::numeric_limits<T>::max());
    if (v <= lo) return std::numeric_limits<T>::lowest();
    if (v >= hi) return std::numeric_limits<T>::max();
    return static_cast<T>(v);
  }
}

std::size_t first_extent(const DatasetCopy& d) { return d.shape.empty() ? 0 : d.shape[0]; }
std::size_t row_size(const DatasetCopy& d) {
  std::size_t r = 1;
  for (std::size_t k = 1; k < d.shape.size(); ++k) r *= d.shape[k];
  return r;
}

void set_value(DatasetCopy& d, ByteStream& in) {
  std::visit(
      [&](auto& v) {
        using T = typename std::decay_t<decltype(v)>::value_type;
        const std::size_t at = in.u16();
        if (v.empty()) return;
        if constexpr (std::is_same_v<T, double>) v[at % v.size()] = edge_double(in);
        else v[at % v.size()] = static_cast<T>(edge_int(in));
      },
      d.values);
}

void swap_values(DatasetCopy& d, ByteStream& in) {
  std::visit(
      [&](auto& v) {
        const std::size_t a = in.u16(), b = in.u16();
        if (!v.empty()) std::swap(v[a % v.size()], v[b % v.size()]);
      },
      d.values);
}

// New first extent: 0, 1, one less, one more, half, double, or a small number.
void resize_rows(DatasetCopy& d, ByteStream& in) {
  if (d.shape.empty()) return;
  const std::size_t rows = first_extent(d), row = row_size(d);
  std::size_t want = 0;
  switch (in.byte() % 7) {
    case 0: want = 0; break;
    case 1: want = 1; break;
    case 2: want = rows > 0 ? rows - 1 : 0; break;
    case 3: want = rows + 1; break;
    case 4: want = rows / 2; break;
    case 5: want = rows * 2; break;
    default: want = in.byte(); break;
  }
  if (row != 0 && want * row > kMaxValues) return;
  std::visit(
      [&](auto& v) {
        using T = typename std::decay_t<decltype(v)>::value_type;
        const std::size_t n = want * row;
        std::vector<T> grown(n);
        for (std::size_t i = 0; i < n; ++i) grown[i] = v.empty() ? T{} : v[i % v.size()];
        v = std::move(grown);
      },
      d.values);
  d.shape[0] = want;
}

// Another shape for the same values: one more dimension, flat, two dimensions swapped,
// or the first split in two.
void reshape(DatasetCopy& d, ByteStream& in) {
  switch (in.byte() % 4) {
    case 0: d.shape.insert(d.shape.begin(), 1); break;
    case 1: d.shape = {test_support::value_count(d)}; break;
    case 2:
      if (d.shape.size() >= 2) std::swap(d.shape[0], d.shape[1]);
      break;
    default:
      if (!d.shape.empty() && d.shape[0] % 2 == 0 && d.shape[0] > 0) {
        d.shape[0] /= 2;
        d.shape.insert(d.shape.begin() + 1, 2);
      }
      break;
  }
  if (d.shape.size() > 4) d.shape = {test_support::value_count(d)};
}

void retype(DatasetCopy& d, ByteStream& in) {
  const std::uint8_t to = in.byte() % 4;
  std::vector<double> as_double = std::visit(
      [](const auto& v) { return std::vector<double>(v.begin(), v.end()); }, d.values);
  const auto convert = [&](auto tag) {
    using T = decltype(tag);
    std::vector<T> out(as_double.size());
    std::transform(as_double.begin(), as_double.end(), out.begin(), to_element<T>);
    return Values{std::move(out)};
  };
  switch (to) {
    case 0: d.values = convert(double{}); break;
    case 1: d.values = convert(std::int64_t{}); break;
    case 2: d.values = convert(std::uint64_t{}); break;
    default: d.values = convert(std::uint8_t{}); break;
  }
}

// A name made from the artifact's own parts and hostile ones, one to three components.
std::string new_name(ByteStream& in, const std::vector<std::string>& names) {
  static const std::vector<std::string> kHostile = {"..", ".", "", "x", "../x", "a b", "0deg", "m0deg", "nan"};
  std::string name;
  const int parts = 1 + in.byte() % 3;
  for (int k = 0; k < parts; ++k) {
    const std::size_t pick = in.u16() % (names.size() + kHostile.size());
    if (k) name += '/';
    name += pick < names.size() ? names[pick] : kHostile[pick - names.size()];
  }
  return name;
}

// Replaces one path component of `name` by one drawn by new_name.
std::string varied_name(const std::string& name, ByteStream& in, const std::vector<std::string>& names) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t slash; (slash = name.find('/', start)) != std::string::npos; start = slash + 1)
    parts.push_back(name.substr(start, slash - start));
  parts.push_back(name.substr(start));
  parts[in.byte() % parts.size()] = new_name(in, names);
  std::string out;
  for (std::size_t k = 0; k < parts.size(); ++k) out += (k ? "/" : "") + parts[k];
  return out;
}

void edit_attribute(ArtifactCopy& copy, ByteStream& in, std::uint8_t op, const std::vector<std::string>& names) {
  auto& attrs = copy.attributes;
  if (op == 4) {  // a new attribute
    attrs.emplace_back(new_name(in, names), AttributeValue{edge_double(in)});
    return;
  }
  if (attrs.empty()) return;
  const std::size_t which = in.u16() % attrs.size();
  auto& [name, value] = attrs[which];
  switch (op) {
    case 0:  // a new value of the same type
      if (std::holds_alternative<double>(value)) value = edge_double(in);
      else if (std::holds_alternative<std::int64_t>(value)) value = edge_int(in);
      else if (std::holds_alternative<std::uint64_t>(value)) value = static_cast<std::uint64_t>(edge_int(in));
      else value = new_name(in, names);
      break;
    case 1:  // another type
      switch (in.byte() % 4) {
        case 0: value = edge_double(in); break;
        case 1: value = edge_int(in); break;
        case 2: value = static_cast<std::uint64_t>(edge_int(in)); break;
        default: value = new_name(in, names); break;
      }
      break;
    case 2:
      attrs.erase(attrs.begin() + static_cast<std::ptrdiff_t>(which));
      break;
    default:  // renamed
      name = new_name(in, names);
      break;
  }
}

}  // namespace

std::uint64_t ByteStream::u64() {
  std::uint64_t v = 0;
  for (int k = 0; k < 8; ++k) v |= std::uint64_t{byte()} << (8 * k);
  return v;
}

std::vector<std::string> name_parts(const ArtifactCopy& copy) {
  std::set<std::string> parts;
  const auto split = [&](const std::string& name) {
    std::size_t start = 0;
    for (std::size_t slash; (slash = name.find('/', start)) != std::string::npos; start = slash + 1)
      parts.insert(name.substr(start, slash - start));
    parts.insert(name.substr(start));
  };
  for (const DatasetCopy& d : copy.datasets) split(d.name);
  for (const auto& a : copy.attributes) split(a.first);
  return {parts.begin(), parts.end()};
}

void apply_edits(ArtifactCopy& copy, ByteStream& in, const std::vector<std::string>& names) {
  for (int e = 0; e < kMaxEdits && !in.done(); ++e) {
    const std::uint8_t op = in.byte() % 14;
    if (op >= 9) {
      edit_attribute(copy, in, static_cast<std::uint8_t>(op - 9), names);
      continue;
    }
    if (copy.datasets.empty()) continue;
    const std::size_t which = in.u16() % copy.datasets.size();
    DatasetCopy& d = copy.datasets[which];
    switch (op) {
      case 0: set_value(d, in); break;
      case 1: swap_values(d, in); break;
      case 2: resize_rows(d, in); break;
      case 3: reshape(d, in); break;
      case 4: retype(d, in); break;
      case 5: copy.datasets.erase(copy.datasets.begin() + static_cast<std::ptrdiff_t>(which)); break;
      case 6: d.name = varied_name(d.name, in, names); break;
      case 7: {  // a copy under another name (an extra direction, estimator, sample)
        DatasetCopy extra = d;
        extra.name = varied_name(d.name, in, names);
        copy.datasets.push_back(std::move(extra));
        break;
      }
      default: d.units = new_name(in, names); break;
    }
  }
}

}  // namespace gsr::fuzz
