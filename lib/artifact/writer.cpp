#include "artifact/writer.hpp"

#include <system_error>

#include "core/error.hpp"
#include "core/sha256.hpp"
#include "gsr/program_version.hpp"

namespace gsr::artifact {
namespace {

hid_t file_type_of(ElementType type) {
  switch (type) {
    case ElementType::f64: return H5T_IEEE_F64LE;
    case ElementType::i64: return H5T_STD_I64LE;
    case ElementType::u64: return H5T_STD_U64LE;
    case ElementType::u8: return H5T_STD_U8LE;
  }
  return H5T_IEEE_F64LE;
}

void write_scalar_attribute(hid_t object, const std::string& name, hid_t file_type,
                            hid_t memory_type, const void* value) {
  Handle space(checked(H5Screate(H5S_SCALAR), "H5Screate"), H5Sclose);
  Handle attribute(checked(H5Acreate2(object, name.c_str(), file_type, space.get(), H5P_DEFAULT,
                                      H5P_DEFAULT),
                           "H5Acreate2"),
                   H5Aclose);
  checked_status(H5Awrite(attribute.get(), memory_type, value), "H5Awrite");
}

void write_attribute(hid_t object, const std::string& name, const AttributeValue& value) {
  if (const auto* s = std::get_if<std::string>(&value)) {
    write_string_attribute(object, name, *s);
  } else if (const auto* i = std::get_if<std::int64_t>(&value)) {
    write_scalar_attribute(object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, i);
  } else if (const auto* u = std::get_if<std::uint64_t>(&value)) {
    write_scalar_attribute(object, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, u);
  } else {
    write_scalar_attribute(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &std::get<double>(value));
  }
}

bool is_reserved(const std::string& name) {
  for (const char* reserved : {attr::format, attr::format_version, attr::stage, attr::program_version,
                               attr::parameters, attr::parameters_sha256, attr::seed,
                               attr::input_sha256sums, attr::content_sha256})
    if (name == reserved) return true;
  return false;
}

}  // namespace

void write_string_attribute(hid_t object, const std::string& name, const std::string& value) {
  Handle type(checked(H5Tcopy(H5T_C_S1), "H5Tcopy"), H5Tclose);
  checked_status(H5Tset_size(type.get(), value.empty() ? 1 : value.size()), "H5Tset_size");
  checked_status(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), "H5Tset_strpad");
  checked_status(H5Tset_cset(type.get(), H5T_CSET_UTF8), "H5Tset_cset");
  const std::string stored = value.empty() ? std::string(1, '\0') : value;
  write_scalar_attribute(object, name, type.get(), type.get(), stored.data());
}

ArtifactWriter::ArtifactWriter(std::filesystem::path final_path, ArtifactType type,
                               Provenance provenance)
    : final_path_(std::move(final_path)) {
  silence_hdf5_errors();
  temp_path_ = final_path_;
  temp_path_ += ".tmp";

  attributes_[attr::format] = type.format;
  attributes_[attr::format_version] = type.version;
  attributes_[attr::stage] = provenance.stage;
  attributes_[attr::program_version] = std::string(GSR_PROGRAM_VERSION);
  attributes_[attr::parameters] = provenance.parameters;
  attributes_[attr::parameters_sha256] = sha256_hex(provenance.parameters);
  attributes_[attr::seed] = provenance.seed;
  // In sha256sum's own format, so `sha256sum -c` run in the artifact's folder checks the
  // inputs. Paths are relative to that folder: the bytes do not depend on where the run
  // folder lives, only on the layout inside it.
  std::string sums;
  const std::filesystem::path here = std::filesystem::absolute(final_path_).parent_path();
  for (const auto& input : provenance.inputs) {
    const std::filesystem::path relative =
        std::filesystem::absolute(input).lexically_normal().lexically_relative(here.lexically_normal());
    sums += sha256_file_hex(input) + "  " + relative.generic_string() + "\n";
  }
  attributes_[attr::input_sha256sums] = sums;

  if (final_path_.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(final_path_.parent_path(), ec);
    if (ec)
      throw Error::input("cannot create the output folder: " + ec.message(),
                         {.file = final_path_.parent_path().string()});
  }
  Handle file_plist(checked(H5Pcreate(H5P_FILE_CREATE), "H5Pcreate"), H5Pclose);
  checked_status(H5Pset_obj_track_times(file_plist.get(), false), "H5Pset_obj_track_times");
  const hid_t file = H5Fcreate(temp_path_.c_str(), H5F_ACC_TRUNC, file_plist.get(), H5P_DEFAULT);
  if (file < 0)
    throw Error::input("cannot create the output file: " + hdf5_error_text(),
                       {.file = temp_path_.string()});
  file_ = Handle(file, H5Fclose);
  try {
    object_plist_ = Handle(checked(H5Pcreate(H5P_DATASET_CREATE), "H5Pcreate"), H5Pclose);
    checked_status(H5Pset_obj_track_times(object_plist_.get(), false), "H5Pset_obj_track_times");
  } catch (...) {
    discard();  // the destructor does not run when the constructor throws
    throw;
  }
}

ArtifactWriter::~ArtifactWriter() {
  if (!committed_) discard();
}

void ArtifactWriter::discard() noexcept {
  file_.reset();
  std::error_code ec;
  std::filesystem::remove(temp_path_, ec);
}

void ArtifactWriter::ensure_groups(const std::string& dataset_name) {
  for (std::size_t slash = dataset_name.find('/'); slash != std::string::npos;
       slash = dataset_name.find('/', slash + 1)) {
    const std::string group = dataset_name.substr(0, slash);
    if (groups_.contains(group)) continue;
    Handle gcpl(checked(H5Pcreate(H5P_GROUP_CREATE), "H5Pcreate"), H5Pclose);
    checked_status(H5Pset_obj_track_times(gcpl.get(), false), "H5Pset_obj_track_times");
    Handle g(checked(H5Gcreate2(file_.get(), group.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT),
                     "H5Gcreate2"),
             H5Gclose);
    groups_.insert(group);
  }
}

void ArtifactWriter::write_raw(const std::string& name, ElementType type, const void* data,
                               std::size_t count, std::vector<std::uint64_t> shape,
                               const std::string& units, const std::string& description) {
  if (committed_) throw Error::internal("dataset '" + name + "' written after commit");
  if (name.empty() || name.front() == '/' || name.back() == '/' || name.find("//") != std::string::npos)
    throw Error::internal("bad dataset name '" + name + "'");
  if (dataset_digests_.contains(name) || groups_.contains(name))
    throw Error::internal("dataset '" + name + "' written twice");
  std::uint64_t elements = 1;
  for (std::uint64_t extent : shape) elements *= extent;
  if (shape.empty() || elements != count)
    throw Error::internal("dataset '" + name + "': shape does not match its " +
                          std::to_string(count) + " elements");
  ensure_groups(name);

  std::vector<hsize_t> dims(shape.begin(), shape.end());
  Handle space(checked(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                       "H5Screate_simple"),
               H5Sclose);
  Handle dataset(checked(H5Dcreate2(file_.get(), name.c_str(), file_type_of(type), space.get(),
                                    H5P_DEFAULT, object_plist_.get(), H5P_DEFAULT),
                         "H5Dcreate2"),
                 H5Dclose);
  if (count > 0)
    checked_status(H5Dwrite(dataset.get(), memory_type_of(type), H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
                   "H5Dwrite");
  const std::string digest =
      dataset_digest(name, type, shape, units, description, data, count * element_size(type));
  write_string_attribute(dataset.get(), attr::units, units);
  write_string_attribute(dataset.get(), attr::description, description);
  write_string_attribute(dataset.get(), attr::sha256, digest);
  dataset_digests_[name] = digest;
}

void ArtifactWriter::attribute(const std::string& name, AttributeValue value) {
  if (is_reserved(name)) throw Error::internal("root attribute '" + name + "' is reserved");
  attributes_[name] = std::move(value);
}

std::string ArtifactWriter::commit() {
  if (committed_) throw Error::internal("artifact committed twice");
  const std::string content = content_digest(dataset_digests_, attributes_);
  attributes_[attr::content_sha256] = content;
  try {
    for (const auto& [name, value] : attributes_) write_attribute(file_.get(), name, value);
    checked_status(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), "H5Fflush");
    const hid_t file = file_.release();  // closed here so that a failing close is reported
    checked_status(H5Fclose(file), "H5Fclose");
  } catch (const Error& e) {  // the destructor removes the temporary file
    throw Error::internal("cannot write the artifact: " + e.message(), {.file = temp_path_.string()});
  }
  std::error_code ec;
  std::filesystem::rename(temp_path_, final_path_, ec);
  if (ec) {
    discard();
    throw Error::input("cannot rename the finished artifact: " + ec.message(),
                       {.file = final_path_.string()});
  }
  committed_ = true;
  return content;
}

}  // namespace gsr::artifact
