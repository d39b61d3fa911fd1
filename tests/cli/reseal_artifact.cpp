// Test fixture: copies an artifact with one value changed and every checksum recomputed
// (a "resealed" edit, which the checksums cannot see), to test the readers' invariants.
//   reseal_artifact IN OUT NAME INDEX VALUE
// NAME is a dataset (element INDEX is set) or a root attribute (INDEX is ignored);
// VALUE is a number ("nan", "inf" accepted), converted to the element's type.
#include <cstdlib>
#include <iostream>
#include <string>
#include <variant>
#include <vector>

#include "stage/tool_help.hpp"
#include "artifact/reader.hpp"
#include "artifact/writer.hpp"
#include "core/error.hpp"

namespace {

template <class T>
void copy_dataset(gsr::artifact::ArtifactWriter& out, const std::string& name, std::vector<T> values,
                  const gsr::artifact::DatasetInfo& info, bool edit, std::size_t index, double value) {
  if (edit) {
    if (index >= values.size()) throw std::runtime_error("index beyond the dataset");
    values[index] = static_cast<T>(value);
  }
  out.write<T>(name, std::span<const T>(values), info.shape, info.units, info.description);
}

}  // namespace

const char* const kUsage = R"(reseal_artifact: a test fixture. Copies artifact IN to OUT with one value changed and
every checksum recomputed, to test the readers' invariants.

usage: reseal_artifact IN OUT NAME INDEX VALUE
  NAME   a dataset (element INDEX is set) or a root attribute (INDEX is ignored)
  VALUE  a number ("nan", "inf" accepted) or, for a text attribute, the text
)";

int main(int argc, char** argv) {
  if (gsr::stage::answered_help_or_version(argc, argv, kUsage)) return 0;
  if (argc != 6) {
    std::cerr << "usage: reseal_artifact IN OUT NAME INDEX VALUE\n";
    return 2;
  }
  try {
    namespace art = gsr::artifact;
    const auto in = art::ArtifactReader::open_any(argv[1]);
    const std::string target = argv[3];
    const std::size_t index = std::stoul(argv[4]);
    const double value = std::strtod(argv[5], nullptr);
    art::ArtifactWriter out(argv[2], {in.format(), in.format_version()},
                            {.stage = in.text("stage"), .parameters = in.text("parameters"),
                             .seed = in.unsigned_integer("seed")});
    bool found = false;
    for (const std::string& name : in.dataset_names()) {
      const auto& info = in.info(name);
      const bool edit = name == target;
      found = found || edit;
      switch (info.type) {
        case art::ElementType::f64: copy_dataset(out, name, in.doubles(name), info, edit, index, value); break;
        case art::ElementType::i64: copy_dataset(out, name, in.int64s(name), info, edit, index, value); break;
        case art::ElementType::u64: copy_dataset(out, name, in.uint64s(name), info, edit, index, value); break;
        case art::ElementType::u8: copy_dataset(out, name, in.uint8s(name), info, edit, index, value); break;
      }
    }
    for (const auto& [name, v] : in.attributes()) {
      if (name == "format" || name == "format_version" || name == "stage" || name == "program_version" ||
          name == "parameters" || name == "parameters_sha256" || name == "seed" || name == "input_sha256sums" ||
          name == "content_sha256")
        continue;
      art::AttributeValue copy = v;
      if (name == target) {
        found = true;
        if (std::holds_alternative<double>(v)) copy = value;
        else if (std::holds_alternative<std::int64_t>(v)) copy = static_cast<std::int64_t>(value);
        else if (std::holds_alternative<std::uint64_t>(v)) copy = static_cast<std::uint64_t>(value);
        else copy = std::string(argv[5]);
      }
      out.attribute(name, copy);
    }
    if (!found) throw std::runtime_error("no dataset or attribute '" + target + "'");
    out.commit();
  } catch (const std::exception& e) {
    std::cerr << "reseal_artifact: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
