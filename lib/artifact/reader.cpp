#include "artifact/reader.hpp"

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <system_error>

#include "core/error.hpp"

namespace gsr::artifact {
namespace {

ErrorContext at(const std::filesystem::path& path, std::string key = {}) {
  return {.file = path.string(), .key = std::move(key)};
}

// Attributes of our artifacts are single values, strings of at most this many bytes.
constexpr std::size_t kMaxAttributeText = 1 << 24;

// An attribute holding more than one value (an array, where the reader expects a scalar)
// is refused before anything is read into a one-value buffer.
void require_single_value(hid_t attribute) {
  Handle space(checked(H5Aget_space(attribute), "H5Aget_space"), H5Sclose);
  const H5S_class_t cls = H5Sget_simple_extent_type(space.get());
  const hssize_t points = H5Sget_simple_extent_npoints(space.get());
  if (cls == H5S_SCALAR || (cls == H5S_SIMPLE && points == 1)) return;
  throw Error::internal("an attribute holds " + std::to_string(points) + " values where one is expected");
}

std::string read_string_attribute(hid_t attribute, hid_t type) {
  if (H5Tis_variable_str(type) != 0) throw Error::internal("a variable-length string attribute (expected fixed-length)");
  const std::size_t size = H5Tget_size(type);
  if (size == 0 || size > kMaxAttributeText)
    throw Error::internal("a string attribute of " + std::to_string(size) + " bytes (at most " +
                          std::to_string(kMaxAttributeText) + ")");
  std::string value(size, '\0');
  checked_status(H5Aread(attribute, type, value.data()), "H5Aread");
  value.erase(std::find(value.begin(), value.end(), '\0'), value.end());
  return value;
}

AttributeValue read_attribute(hid_t attribute) {
  require_single_value(attribute);
  Handle type(checked(H5Aget_type(attribute), "H5Aget_type"), H5Tclose);
  switch (H5Tget_class(type.get())) {
    case H5T_STRING:
      return read_string_attribute(attribute, type.get());
    case H5T_INTEGER:
      if (H5Tget_sign(type.get()) == H5T_SGN_NONE) {
        std::uint64_t u = 0;
        checked_status(H5Aread(attribute, H5T_NATIVE_UINT64, &u), "H5Aread");
        return u;
      } else {
        std::int64_t i = 0;
        checked_status(H5Aread(attribute, H5T_NATIVE_INT64, &i), "H5Aread");
        return i;
      }
    case H5T_FLOAT: {
      double d = 0.0;
      checked_status(H5Aread(attribute, H5T_NATIVE_DOUBLE, &d), "H5Aread");
      return d;
    }
    default:
      throw Error::internal("unsupported attribute type");
  }
}

// Reads every attribute of `object` (name order).
std::map<std::string, AttributeValue> read_attributes(hid_t object) {
  std::map<std::string, AttributeValue> out;
  H5O_info_t info;
  checked_status(H5Oget_info2(object, &info, H5O_INFO_NUM_ATTRS), "H5Oget_info2");
  for (hsize_t k = 0; k < info.num_attrs; ++k) {
    Handle a(checked(H5Aopen_by_idx(object, ".", H5_INDEX_NAME, H5_ITER_INC, k, H5P_DEFAULT, H5P_DEFAULT),
                     "H5Aopen_by_idx"),
             H5Aclose);
    const ssize_t length = H5Aget_name(a.get(), 0, nullptr);
    if (length < 0 || static_cast<std::size_t>(length) > kMaxAttributeText)
      throw Error::internal("an attribute name cannot be read");
    std::string name(static_cast<std::size_t>(length), '\0');
    H5Aget_name(a.get(), name.size() + 1, name.data());
    out[name] = read_attribute(a.get());
  }
  return out;
}

std::optional<ElementType> element_type_in_file(hid_t type) {
  const H5T_class_t cls = H5Tget_class(type);
  const std::size_t size = H5Tget_size(type);
  if (cls == H5T_FLOAT && size == 8) return ElementType::f64;
  if (cls == H5T_INTEGER && size == 8)
    return H5Tget_sign(type) == H5T_SGN_NONE ? ElementType::u64 : ElementType::i64;
  if (cls == H5T_INTEGER && size == 1 && H5Tget_sign(type) == H5T_SGN_NONE) return ElementType::u8;
  return std::nullopt;
}

// Full paths of all datasets below the root.
std::vector<std::string> list_datasets(hid_t file) {
  std::vector<std::string> names;
  checked_status(H5Ovisit2(
                     file, H5_INDEX_NAME, H5_ITER_INC,
                     [](hid_t, const char* name, const H5O_info_t* info, void* data) -> herr_t {
                       if (info->type == H5O_TYPE_DATASET)
                         static_cast<std::vector<std::string>*>(data)->emplace_back(name);
                       return 0;
                     },
                     &names, H5O_INFO_BASIC),
                 "H5Ovisit2");
  std::sort(names.begin(), names.end());
  return names;
}

bool crash_guard = true;  // ArtifactReader::set_crash_guard

}  // namespace

void ArtifactReader::set_crash_guard(bool on) { crash_guard = on; }

// libhdf5 1.10 can crash (not fail) on some damaged object headers, depending on what
// earlier reads left in its recycled memory. A forked child, whose memory is an exact copy
// of ours, reads the file first: it does exactly what we would do, so if it survives, so
// will we, and if it crashes, the file is refused as bad input instead of killing the stage.
void ArtifactReader::survive_reading(const std::filesystem::path& path, const ArtifactType& expected) {
  if (!crash_guard) return;
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child < 0) return;  // no process to spare: read it directly
  if (child == 0) {
    const rlimit no_core{0, 0};
    ::setrlimit(RLIMIT_CORE, &no_core);  // a crash here is expected, not worth a core file
    int code = 0;
    try {
      ArtifactReader probe(path);
      probe.load(expected);
    } catch (...) {
      code = 2;
    }
    ::_exit(code);
  }
  int status = 0;
  for (;;) {
    if (::waitpid(child, &status, WUNTRACED) < 0) {
      if (errno == EINTR) continue;
      return;  // nothing to wait for: read it directly
    }
    // Stopped from outside (kill -STOP): nobody else knows of this process to resume it.
    if (WIFSTOPPED(status)) {
      ::kill(child, SIGCONT);
      continue;
    }
    break;
  }
  if (!WIFSIGNALED(status)) return;
  const int signal = WTERMSIG(status);
  // Only a signal of the reading itself says the file is damaged; a process killed from
  // outside (SIGKILL by hand or by the kernel's out-of-memory killer, SIGTERM) has not
  // judged the file.
  if (signal == SIGSEGV || signal == SIGBUS || signal == SIGILL || signal == SIGFPE || signal == SIGABRT)
    throw Error::input("damaged HDF5 file: the HDF5 library crashes reading it (signal " + std::to_string(signal) + ")",
                       at(path));
  throw Error::internal("the process that checks the file before reading it was killed from outside (signal " +
                            std::to_string(signal) +
                            "; SIGKILL is also the kernel's out-of-memory killer): the file was not judged",
                        at(path));
}

ArtifactReader ArtifactReader::open(const std::filesystem::path& path, const ArtifactType& expected) {
  survive_reading(path, expected);
  ArtifactReader reader(path);
  reader.load(expected);
  return reader;
}

ArtifactReader ArtifactReader::open_any(const std::filesystem::path& path) {
  return open(path, ArtifactType{.format = "", .version = 0});
}

void ArtifactReader::load(const ArtifactType& expected) {
  silence_hdf5_errors();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path_, ec))
    throw Error::input("no such artifact", at(path_));
  const std::uint64_t file_size = std::filesystem::file_size(path_, ec);
  if (ec || file_size == 0) throw Error::input("empty file, not an artifact", at(path_));
  // The bytes the file occupies on disk. A sparse file (holes that read as zeros) can
  // declare gigabytes in a few kilobytes; the writer never makes one. A filesystem that
  // compresses may store less than the apparent size, hence the slack; one that reports
  // no blocks at all is not judged.
  struct stat status {};
  const std::uint64_t stored = ::stat(path_.c_str(), &status) == 0 ? std::uint64_t(status.st_blocks) * 512 : 0;
  const std::uint64_t most_declared = stored == 0 ? file_size : std::min(file_size, 4 * stored + (std::uint64_t{16} << 20));
  std::uint64_t declared = 0;
  if (H5Fis_hdf5(path_.c_str()) <= 0)
    throw Error::input("not an HDF5 file (no HDF5 signature)", at(path_));

  const hid_t file_id = H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_id < 0) {
    const std::string detail = hdf5_error_text();
    if (detail.find("truncated") != std::string::npos)
      throw Error::input("truncated file (shorter than its HDF5 superblock says): " + detail, at(path_));
    throw Error::input("damaged HDF5 file, cannot open it: " + detail, at(path_));
  }
  Handle file(file_id, H5Fclose);

  try {
    attributes_ = read_attributes(file.get());
  } catch (const Error& e) {
    throw Error::input("damaged root attributes: " + e.message(), at(path_));
  }
  const auto text_attr = [&](const char* name) -> std::string {
    auto it = attributes_.find(name);
    if (it == attributes_.end() || !std::holds_alternative<std::string>(it->second))
      throw Error::input("not a pipeline artifact (no text attribute '" + std::string(name) + "')",
                         at(path_));
    return std::get<std::string>(it->second);
  };
  const std::string format = text_attr(attr::format);
  if (!expected.format.empty() && format != expected.format)
    throw Error::input("wrong kind of artifact",
                       {.file = path_.string(), .key = attr::format, .value = "'" + format + "'",
                        .expected = "'" + expected.format + "'"});
  auto version = attributes_.find(attr::format_version);
  if (version == attributes_.end() || !std::holds_alternative<std::int64_t>(version->second))
    throw Error::input("not a pipeline artifact (no integer attribute 'format_version')", at(path_));
  if (!expected.format.empty() && std::get<std::int64_t>(version->second) != expected.version)
    throw Error::input("unsupported format version of '" + format + "'",
                       {.file = path_.string(), .key = attr::format_version,
                        .value = std::to_string(std::get<std::int64_t>(version->second)),
                        .expected = std::to_string(expected.version)});
  const std::string stored_content = text_attr(attr::content_sha256);

  std::vector<std::string> names;
  try {
    names = list_datasets(file.get());
  } catch (const Error& e) {
    throw Error::input("damaged HDF5 structure: " + e.message(), at(path_));
  }
  std::map<std::string, std::string> digests;
  for (const std::string& name : names) {
    Dataset d;
    std::string stored_digest;
    try {
      Handle set(checked(H5Dopen2(file.get(), name.c_str(), H5P_DEFAULT), "H5Dopen2"), H5Dclose);
      Handle type(checked(H5Dget_type(set.get()), "H5Dget_type"), H5Tclose);
      auto element = element_type_in_file(type.get());
      if (!element) throw Error::internal("unsupported element type");
      d.info.type = *element;
      Handle space(checked(H5Dget_space(set.get()), "H5Dget_space"), H5Sclose);
      const int rank = H5Sget_simple_extent_ndims(space.get());
      if (rank < 0 || rank > 8) throw Error::internal("a dataspace of rank " + std::to_string(rank));
      std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
      H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
      // Artifacts are written uncompressed: a dataset larger than the file is declared,
      // not stored (checked before any allocation, and without overflow).
      std::uint64_t count = 1;
      const std::uint64_t limit = file_size / element_size(*element);
      for (hsize_t extent : dims) {
        d.info.shape.push_back(extent);
        if (extent != 0 && count > limit / extent)
          throw Error::internal("it declares more values than the file of " + std::to_string(file_size) +
                                " bytes can hold");
        count *= extent;
      }
      declared += count * element_size(*element);
      if (declared > most_declared)
        throw Error::internal("its datasets declare " + std::to_string(declared) + " bytes and only " +
                              std::to_string(stored) + " are stored on disk (a sparse file?)");
      d.bytes.resize(count * element_size(*element));
      if (count > 0)
        checked_status(H5Dread(set.get(), memory_type_of(*element), H5S_ALL, H5S_ALL, H5P_DEFAULT,
                               d.bytes.data()),
                       "H5Dread");
      const auto attrs = read_attributes(set.get());
      const auto get = [&](const char* key) {
        auto it = attrs.find(key);
        if (it == attrs.end() || !std::holds_alternative<std::string>(it->second))
          throw Error::internal(std::string("no attribute '") + key + "'");
        return std::get<std::string>(it->second);
      };
      d.info.units = get(attr::units);
      d.info.description = get(attr::description);
      stored_digest = get(attr::sha256);
    } catch (const Error& e) {
      throw Error::input("damaged dataset, cannot read it: " + e.message(), at(path_, "dataset '" + name + "'"));
    }
    const std::string digest = dataset_digest(name, d.info.type, d.info.shape, d.info.units,
                                              d.info.description, d.bytes.data(), d.bytes.size());
    if (digest != stored_digest)
      throw Error::input("corrupted dataset: its contents do not match its checksum",
                         at(path_, "dataset '" + name + "'"));
    digests[name] = digest;
    datasets_.emplace(name, std::move(d));
  }
  if (content_digest(digests, attributes_) != stored_content)
    throw Error::input("content_sha256 mismatch: root attributes or the list of datasets were altered",
                       at(path_, attr::content_sha256));
}

std::vector<std::string> ArtifactReader::dataset_names() const {
  std::vector<std::string> names;
  for (const auto& [name, d] : datasets_) names.push_back(name);
  return names;
}

const DatasetInfo& ArtifactReader::info(const std::string& name) const {
  auto it = datasets_.find(name);
  if (it == datasets_.end()) throw Error::input("missing dataset", at(path_, "dataset '" + name + "'"));
  return it->second.info;
}

const ArtifactReader::Dataset& ArtifactReader::dataset(const std::string& name, ElementType type) const {
  auto it = datasets_.find(name);
  if (it == datasets_.end()) throw Error::input("missing dataset", at(path_, "dataset '" + name + "'"));
  if (it->second.info.type != type)
    throw Error::input("dataset of another element type",
                       {.file = path_.string(), .key = "dataset '" + name + "'",
                        .value = element_type_name(it->second.info.type), .expected = element_type_name(type)});
  return it->second;
}

const AttributeValue& ArtifactReader::attribute(const std::string& name) const {
  auto it = attributes_.find(name);
  if (it == attributes_.end()) throw Error::input("missing root attribute", at(path_, name));
  return it->second;
}

namespace {
template <class T>
T attribute_as(const AttributeValue& value, const std::filesystem::path& path, const std::string& name,
               const char* expected) {
  if (const T* v = std::get_if<T>(&value)) return *v;
  throw Error::input("root attribute of another type", {.file = path.string(), .key = name, .expected = expected});
}
}  // namespace

std::string ArtifactReader::text(const std::string& name) const {
  return attribute_as<std::string>(attribute(name), path_, name, "text");
}
std::string ArtifactReader::choice(const std::string& name, const std::vector<std::string>& allowed) const {
  std::string value = text(name);
  if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return value;
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
  throw Error::input("value not allowed", {.file = path_.string(), .key = name, .value = "'" + value + "'",
                                           .expected = "one of " + list});
}
std::int64_t ArtifactReader::integer(const std::string& name) const {
  return attribute_as<std::int64_t>(attribute(name), path_, name, "a signed integer");
}
std::uint64_t ArtifactReader::unsigned_integer(const std::string& name) const {
  return attribute_as<std::uint64_t>(attribute(name), path_, name, "an unsigned integer");
}
double ArtifactReader::number(const std::string& name) const {
  return attribute_as<double>(attribute(name), path_, name, "a floating-point number");
}

}  // namespace gsr::artifact
