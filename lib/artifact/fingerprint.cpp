#include "artifact/fingerprint.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/sha256.hpp"

namespace gsr::artifact {

namespace {

// The values of any dataset as doubles, and its raw bytes.
std::vector<double> as_doubles(const ArtifactReader& r, const std::string& name, std::string* bytes) {
  std::vector<double> out;
  auto take = [&](const auto& values) {
    if (bytes) bytes->assign(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(values[0]));
    out.assign(values.begin(), values.end());
  };
  switch (r.info(name).type) {
    case ElementType::f64: take(r.doubles(name)); break;
    case ElementType::i64: take(r.int64s(name)); break;
    case ElementType::u64: take(r.uint64s(name)); break;
    case ElementType::u8: take(r.uint8s(name)); break;
  }
  return out;
}

// Doubles ordered as integers, so that neighbouring doubles differ by 1.
std::int64_t ordered(double v) {
  const auto i = std::bit_cast<std::int64_t>(v);
  return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
}

}  // namespace

std::vector<DatasetFingerprint> fingerprints(const ArtifactReader& artifact) {
  std::vector<DatasetFingerprint> out;
  for (const std::string& name : artifact.dataset_names()) {
    DatasetFingerprint f;
    f.name = name;
    std::string bytes;
    const std::vector<double> v = as_doubles(artifact, name, &bytes);
    f.sha256 = sha256_hex(bytes);
    f.count = v.size();
    for (double x : v) {
      f.sum_abs += std::fabs(x);
      f.max_abs = std::isnan(x) || std::isnan(f.max_abs) ? std::numeric_limits<double>::quiet_NaN()
                                                          : std::max(f.max_abs, std::fabs(x));
    }
    out.push_back(f);
  }
  return out;
}

std::optional<ValueDifference> first_difference(const ArtifactReader& a, const ArtifactReader& b,
                                                const std::string& dataset) {
  std::string ba, bb;  // raw bytes: 64-bit integers above 2^53 are compared exactly
  const std::vector<double> va = as_doubles(a, dataset, &ba), vb = as_doubles(b, dataset, &bb);
  const bool same_type = a.info(dataset).type == b.info(dataset).type;
  const bool f64 = same_type && a.info(dataset).type == ElementType::f64;
  if (!same_type || va.size() != vb.size())
    return ValueDifference{.layout_differs = true, .count_a = va.size(), .count_b = vb.size()};
  const std::size_t n = va.size();
  const std::size_t width = va.empty() ? 0 : ba.size() / va.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (std::memcmp(ba.data() + k * width, bb.data() + k * width, width) == 0) continue;
    ValueDifference d{.index = k, .a = va[k], .b = vb[k], .count_a = n, .count_b = n};
    const double scale = std::max(std::fabs(va[k]), std::fabs(vb[k]));
    d.relative = scale > 0 ? std::fabs(va[k] - vb[k]) / scale : 0.0;
    if (f64) {  // saturated: values of opposite sign far apart exceed 64 bits
      const __int128 u = static_cast<__int128>(ordered(vb[k])) - ordered(va[k]);
      const __int128 lim = std::numeric_limits<std::int64_t>::max();
      d.ulps = static_cast<std::int64_t>(u > lim ? lim : (u < -lim ? -lim : u));
    }
    return d;
  }
  return std::nullopt;
}

}  // namespace gsr::artifact
