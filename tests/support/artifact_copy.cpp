#include "support/artifact_copy.hpp"

#include <algorithm>

namespace gsr::test_support {

namespace {

namespace art = gsr::artifact;

bool is_provenance(const std::string& name) {
  for (const char* reserved : {art::attr::format, art::attr::format_version, art::attr::stage,
                               art::attr::program_version, art::attr::parameters, art::attr::parameters_sha256,
                               art::attr::seed, art::attr::input_sha256sums, art::attr::content_sha256})
    if (name == reserved) return true;
  return false;
}

Values values_of(const art::ArtifactReader& in, const std::string& name, art::ElementType type) {
  switch (type) {
    case art::ElementType::f64: return in.doubles(name);
    case art::ElementType::i64: return in.int64s(name);
    case art::ElementType::u64: return in.uint64s(name);
    case art::ElementType::u8: return in.uint8s(name);
  }
  return {};
}

}  // namespace

std::size_t value_count(const DatasetCopy& d) {
  return std::visit([](const auto& v) { return v.size(); }, d.values);
}

ArtifactCopy read_copy(const std::filesystem::path& path) {
  const auto in = art::ArtifactReader::open_any(path);
  ArtifactCopy copy{.type = {in.format(), in.format_version()},
                    .provenance = {.stage = in.text(art::attr::stage),
                                   .parameters = in.text(art::attr::parameters),
                                   .seed = in.unsigned_integer(art::attr::seed)}};
  for (const std::string& name : in.dataset_names()) {
    const art::DatasetInfo& info = in.info(name);
    copy.datasets.push_back({.name = name, .shape = info.shape, .units = info.units,
                             .description = info.description, .values = values_of(in, name, info.type)});
  }
  for (const auto& [name, value] : in.attributes())
    if (!is_provenance(name)) copy.attributes.emplace_back(name, value);
  return copy;
}

void write_copy(const ArtifactCopy& copy, const std::filesystem::path& path) {
  art::ArtifactWriter out(path, copy.type, copy.provenance);
  for (const DatasetCopy& d : copy.datasets)
    std::visit(
        [&](const auto& v) {
          using T = typename std::decay_t<decltype(v)>::value_type;
          out.write<T>(d.name, std::span<const T>(v), d.shape, d.units, d.description);
        },
        d.values);
  for (const auto& [name, value] : copy.attributes) out.attribute(name, value);
  out.commit();
}

}  // namespace gsr::test_support
