// Test fixture: copies an artifact with one edit and every checksum recomputed (a
// "resealed" edit, which the checksums cannot see), to test the readers' schemas.
//   reseal_artifact IN OUT NAME INDEX VALUE   one value changed
//   reseal_artifact IN OUT NAME EDIT          one dataset or attribute reshaped
// NAME is a dataset or a root attribute; VALUE is a number ("nan", "inf" accepted),
// converted to the element's type. EDIT: empty, shorter, longer, doubled, rank, retype,
// delete. The input is read without its schema (it may itself be an edited copy).
#include <cstdlib>
#include <iostream>
#include <string>
#include <variant>
#include <vector>

#include "artifact/reader.hpp"
#include "artifact/writer.hpp"
#include "core/error.hpp"
#include "stage/tool_help.hpp"

namespace {

namespace art = gsr::artifact;

struct Edit {
  std::string target;
  std::string kind;  // "value" or one of the reshaping edits
  std::size_t index = 0;
  double value = 0.0;
  std::string text;
};

template <class T>
void copy_dataset(art::ArtifactWriter& out, const std::string& name, std::vector<T> values, const art::DatasetInfo& info,
                  const Edit& e) {
  std::vector<std::uint64_t> shape = info.shape;
  if (name == e.target) {
    const std::uint64_t row = shape.size() > 1 ? values.size() / std::max<std::uint64_t>(shape[0], 1) : 1;
    if (e.kind == "value") {
      if (e.index >= values.size()) throw std::runtime_error("index beyond the dataset");
      values[e.index] = static_cast<T>(e.value);
    } else if (e.kind == "empty") {
      values.clear();
      shape[0] = 0;
    } else if (e.kind == "shorter") {
      if (shape[0] == 0) throw std::runtime_error("an empty dataset has no shorter form");
      values.resize(values.size() - row);
      shape[0] -= 1;
    } else if (e.kind == "longer") {
      values.insert(values.end(), values.end() - static_cast<std::ptrdiff_t>(std::min<std::size_t>(row, values.size())),
                    values.end());
      if (values.size() == 0) values.push_back(T{});
      shape[0] += 1;
    } else if (e.kind == "doubled") {
      const std::vector<T> copy = values;
      values.insert(values.end(), copy.begin(), copy.end());
      shape[0] *= 2;
    } else if (e.kind == "rank") {
      shape.insert(shape.begin(), 1);  // the same values with one more dimension
    } else if (e.kind == "retype") {
      std::vector<double> as_double(values.begin(), values.end());
      std::vector<std::int64_t> as_int(values.begin(), values.end());
      if constexpr (std::is_same_v<T, double>)
        out.write<std::int64_t>(name, std::span<const std::int64_t>(as_int), shape, info.units, info.description);
      else
        out.write<double>(name, std::span<const double>(as_double), shape, info.units, info.description);
      return;
    } else if (e.kind == "delete") {
      return;
    } else {
      throw std::runtime_error("unknown edit '" + e.kind + "'");
    }
  }
  out.write<T>(name, std::span<const T>(values), shape, info.units, info.description);
}

art::AttributeValue edited_attribute(const art::AttributeValue& v, const Edit& e) {
  if (e.kind == "retype")
    return std::holds_alternative<std::string>(v) ? art::AttributeValue{1.0} : art::AttributeValue{std::string("x")};
  if (e.kind != "value") throw std::runtime_error("edit '" + e.kind + "' is for datasets (attributes: value, retype, delete)");
  if (std::holds_alternative<double>(v)) return e.value;
  if (std::holds_alternative<std::int64_t>(v)) return static_cast<std::int64_t>(e.value);
  if (std::holds_alternative<std::uint64_t>(v)) return static_cast<std::uint64_t>(e.value);
  return e.text;
}

}  // namespace

const char* const kUsage = R"(reseal_artifact: a test fixture. Copies artifact IN to OUT with one edit and every
checksum recomputed, to test the readers' schemas.

usage: reseal_artifact IN OUT NAME INDEX VALUE
       reseal_artifact IN OUT NAME EDIT
  NAME   a dataset or a root attribute (INDEX is ignored for an attribute)
  VALUE  a number ("nan", "inf" accepted) or, for a text attribute, the text
  EDIT   empty, shorter, longer, doubled, rank (one more dimension), retype (f64 <-> i64,
         number <-> text), delete
)";

int main(int argc, char** argv) {
  if (gsr::stage::answered_help_or_version(argc, argv, kUsage)) return 0;
  if (argc != 6 && argc != 5) {
    std::cerr << "usage: reseal_artifact IN OUT NAME INDEX VALUE | IN OUT NAME EDIT\n";
    return 2;
  }
  try {
    Edit e{.target = argv[3], .kind = argc == 6 ? "value" : argv[4]};
    if (argc == 6) {
      e.index = std::stoul(argv[4]);
      e.value = std::strtod(argv[5], nullptr);
      e.text = argv[5];
    }
    const auto in = art::ArtifactReader::open_any(argv[1]);
    art::ArtifactWriter out(argv[2], {in.format(), in.format_version()},
                            {.stage = in.text("stage"), .parameters = in.text("parameters"),
                             .seed = in.unsigned_integer("seed")});
    bool found = false;
    for (const std::string& name : in.dataset_names()) {
      const auto& info = in.info(name);
      found = found || name == e.target;
      switch (info.type) {
        case art::ElementType::f64: copy_dataset(out, name, in.doubles(name), info, e); break;
        case art::ElementType::i64: copy_dataset(out, name, in.int64s(name), info, e); break;
        case art::ElementType::u64: copy_dataset(out, name, in.uint64s(name), info, e); break;
        case art::ElementType::u8: copy_dataset(out, name, in.uint8s(name), info, e); break;
      }
    }
    for (const auto& [name, v] : in.attributes()) {
      if (name == "format" || name == "format_version" || name == "stage" || name == "program_version" ||
          name == "parameters" || name == "parameters_sha256" || name == "seed" || name == "input_sha256sums" ||
          name == "content_sha256")
        continue;
      if (name != e.target) {
        out.attribute(name, v);
        continue;
      }
      found = true;
      if (e.kind != "delete") out.attribute(name, edited_attribute(v, e));
    }
    if (!found) throw std::runtime_error("no dataset or attribute '" + e.target + "'");
    out.commit();
  } catch (const std::exception& ex) {
    std::cerr << "reseal_artifact: " << ex.what() << '\n';
    return 1;
  }
  return 0;
}
