// Test fixture: copies an artifact with one edit and every checksum recomputed (a
// "resealed" edit, which the checksums cannot see), to test the readers' schemas.
//   reseal_artifact IN OUT NAME INDEX VALUE   one value changed
//   reseal_artifact IN OUT NAME EDIT          one dataset or attribute reshaped
// NAME is a dataset or a root attribute; VALUE is a number ("nan", "inf" accepted),
// converted to the element's type. EDIT: empty, shorter, longer, doubled, rank, retype,
// delete. The input is read without its schema (it may itself be an edited copy).
#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>
#include <variant>
#include <vector>

#include "support/artifact_copy.hpp"
#include "core/error.hpp"
#include "stage/tool_help.hpp"

namespace {

namespace art = gsr::artifact;
using gsr::test_support::DatasetCopy;

struct Edit {
  std::string target;
  std::string kind;  // "value" or one of the reshaping edits
  std::size_t index = 0;
  double value = 0.0;
  std::string text;
};

// Applies `e` to dataset `d`; false: delete it.
bool edit_dataset(DatasetCopy& d, const Edit& e) {
  if (e.kind == "delete") return false;
  if (e.kind == "retype") {
    d.values = std::visit(
        [](const auto& v) -> gsr::test_support::Values {
          using T = typename std::decay_t<decltype(v)>::value_type;
          if constexpr (std::is_same_v<T, double>) return std::vector<std::int64_t>(v.begin(), v.end());
          else return std::vector<double>(v.begin(), v.end());
        },
        d.values);
    return true;
  }
  if (e.kind == "rank") {
    d.shape.insert(d.shape.begin(), 1);  // the same values with one more dimension
    return true;
  }
  std::visit(
      [&](auto& values) {
        using T = typename std::decay_t<decltype(values)>::value_type;
        std::vector<std::uint64_t>& shape = d.shape;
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
          const std::vector<T> last(values.end() - static_cast<std::ptrdiff_t>(std::min<std::size_t>(row, values.size())),
                                    values.end());
          values.insert(values.end(), last.begin(), last.end());
          if (values.empty()) values.push_back(T{});
          shape[0] += 1;
        } else if (e.kind == "doubled") {
          const std::vector<T> copy = values;
          values.insert(values.end(), copy.begin(), copy.end());
          shape[0] *= 2;
        } else {
          throw std::runtime_error("unknown edit '" + e.kind + "'");
        }
      },
      d.values);
  return true;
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
    gsr::test_support::ArtifactCopy copy = gsr::test_support::read_copy(argv[1]);
    bool found = false;
    std::erase_if(copy.datasets, [&](DatasetCopy& d) {
      if (d.name != e.target) return false;
      found = true;
      return !edit_dataset(d, e);
    });
    std::erase_if(copy.attributes, [&](auto& attribute) {
      if (attribute.first != e.target) return false;
      found = true;
      if (e.kind == "delete") return true;
      attribute.second = edited_attribute(attribute.second, e);
      return false;
    });
    if (!found) throw std::runtime_error("no dataset or attribute '" + e.target + "'");
    gsr::test_support::write_copy(copy, argv[2]);
  } catch (const std::exception& ex) {
    std::cerr << "reseal_artifact: " << ex.what() << '\n';
    return 1;
  }
  return 0;
}
