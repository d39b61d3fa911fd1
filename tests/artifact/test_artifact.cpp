// The HDF5 artifact layer: byte-identical files, bit-exact doubles, and a clear
// bad-input error (exit code 2) for every kind of damaged or foreign file.
#include <doctest/doctest.h>
#include <hdf5.h>
#include <sys/stat.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "artifact/reader.hpp"
#include "artifact/writer.hpp"
#include "core/error.hpp"
#include "core/sha256.hpp"

namespace fs = std::filesystem;
using gsr::artifact::ArtifactReader;
using gsr::artifact::ArtifactType;
using gsr::artifact::ArtifactWriter;

namespace {

const ArtifactType kType{"gsr.test", 3};

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("gsr-artifact-test-" + std::to_string(::getpid()) + "-" +
                                        std::to_string(counter()++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  static int& counter() {
    static int n = 0;
    return n;
  }
};

double from_bits(std::uint64_t bits) { return std::bit_cast<double>(bits); }

const std::vector<double> kSpecial = {
    0.0, -0.0, 1.0, -1.5, std::numeric_limits<double>::denorm_min(), -from_bits(0x000fffffffffffffULL),
    std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
    from_bits(0x7ff8000000000001ULL),  // quiet NaN with a payload
    from_bits(0xfff4000000000abcULL),  // negative signalling-pattern NaN with a payload
    0x1.fffffffffffffp+1023, 0.1};

void write_sample(const fs::path& path, const ArtifactType& type = kType) {
  ArtifactWriter out(path, type, {.stage = "test", .parameters = "a: 1\n", .seed = 42});
  out.write<double>("special", kSpecial, "1", "IEEE special values");
  std::vector<double> ramp(1000);
  for (std::size_t i = 0; i < ramp.size(); ++i) ramp[i] = 0.001 * static_cast<double>(i);
  out.write<double>("state/x", std::span<const double>(ramp), {500, 2}, "length", "positions");
  out.write<std::int64_t>("state/ids", std::vector<std::int64_t>{3, -1, 7}, "1", "ids");
  out.write<std::uint8_t>("state/flags", std::vector<std::uint8_t>{0, 1, 255}, "1", "flags");
  out.write<std::uint64_t>("rng", std::vector<std::uint64_t>{~0ULL, 1}, "1", "state words");
  out.write<double>("empty", std::vector<double>{}, "1", "no elements");
  out.attribute("note", std::string("hello"));
  out.attribute("dt", 2.5e-4);
  out.commit();
}

// Error raised by opening `path` (must be a bad-input gsr::Error).
std::string open_error(const fs::path& path, const ArtifactType& type = kType) {
  try {
    ArtifactReader::open(path, type);
  } catch (const gsr::Error& e) {
    CHECK(e.exit_code() == 2);
    return e.what();
  }
  FAIL("opening " << path << " did not fail");
  return "";
}

// File offset of a dataset's raw data (contiguous layout).
haddr_t data_offset(const fs::path& path, const char* dataset) {
  hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  hid_t set = H5Dopen2(file, dataset, H5P_DEFAULT);
  const haddr_t offset = H5Dget_offset(set);
  H5Dclose(set);
  H5Fclose(file);
  return offset;
}

// Adds a dataset "huge" of 2^28 doubles that is declared, never written.
void declare_huge_dataset(const fs::path& path) {
  hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hsize_t n = hsize_t{1} << 28;
  hid_t space = H5Screate_simple(1, &n, nullptr);
  hid_t set = H5Dcreate2(file, "huge", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dclose(set);
  H5Sclose(space);
  H5Fclose(file);
}

void flip_byte(const fs::path& path, std::streamoff offset) {
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(offset);
  char c = 0;
  f.read(&c, 1);
  c = static_cast<char>(c ^ 0x10);
  f.seekp(offset);
  f.write(&c, 1);
}

}  // namespace

TEST_CASE("writing the same artifact twice gives byte-identical files") {
  TempDir dir;
  write_sample(dir.path / "a.h5");
  write_sample(dir.path / "b.h5");
  CHECK(gsr::sha256_file_hex(dir.path / "a.h5") == gsr::sha256_file_hex(dir.path / "b.h5"));
  CHECK_FALSE(fs::exists(dir.path / "a.h5.tmp"));
}

TEST_CASE("doubles and integers read back bit-exact") {
  TempDir dir;
  write_sample(dir.path / "a.h5");
  const ArtifactReader in = ArtifactReader::open(dir.path / "a.h5", kType);
  const std::vector<double> special = in.doubles("special");
  REQUIRE(special.size() == kSpecial.size());
  for (std::size_t i = 0; i < kSpecial.size(); ++i)
    CHECK(std::bit_cast<std::uint64_t>(special[i]) == std::bit_cast<std::uint64_t>(kSpecial[i]));
  CHECK(in.info("state/x").shape == std::vector<std::uint64_t>{500, 2});
  CHECK(in.info("state/x").units == "length");
  CHECK(in.info("state/x").description == "positions");
  CHECK(in.doubles("state/x")[999] == 0.999);
  CHECK(in.int64s("state/ids") == std::vector<std::int64_t>{3, -1, 7});
  CHECK(in.uint8s("state/flags") == std::vector<std::uint8_t>{0, 1, 255});
  CHECK(in.uint64s("rng") == std::vector<std::uint64_t>{~0ULL, 1});
  CHECK(in.doubles("empty").empty());
  CHECK(in.text("note") == "hello");
  CHECK(in.number("dt") == 2.5e-4);
  CHECK(in.text("stage") == "test");
  CHECK(in.text("parameters") == "a: 1\n");
  CHECK(in.text("parameters_sha256") == gsr::sha256_hex("a: 1\n"));
  CHECK(in.unsigned_integer("seed") == 42);
  CHECK_FALSE(in.text("program_version").empty());
  CHECK_THROWS_WITH(in.doubles("nope"), doctest::Contains("missing dataset"));
  CHECK_THROWS_WITH(in.doubles("state/ids"), doctest::Contains("another element type"));
}

TEST_CASE("input files are recorded with their SHA-256, in sha256sum's format, relative to the artifact") {
  TempDir dir;
  write_sample(dir.path / "in.h5");
  const fs::path out_path = dir.path / "out.h5";
  {
    ArtifactWriter out(out_path, kType, {.stage = "next", .inputs = {dir.path / "in.h5"}});
    out.write<double>("x", std::vector<double>{1.0}, "1", "x");
    out.commit();
  }
  const std::string sums = ArtifactReader::open(out_path, kType).text("input_sha256sums");
  // Relative to the artifact's folder (here the same folder).
  CHECK(sums == gsr::sha256_file_hex(dir.path / "in.h5") + "  in.h5\n");
  {
    ArtifactWriter out(dir.path / "sub" / "out2.h5", kType, {.stage = "next", .inputs = {dir.path / "in.h5"}});
    out.write<double>("x", std::vector<double>{1.0}, "1", "x");
    out.commit();
  }
  CHECK(ArtifactReader::open(dir.path / "sub" / "out2.h5", kType).text("input_sha256sums") ==
        gsr::sha256_file_hex(dir.path / "in.h5") + "  ../in.h5\n");
}

TEST_CASE("one flipped byte inside a dataset names the file and the dataset") {
  TempDir dir;
  const fs::path path = dir.path / "a.h5";
  write_sample(path);
  flip_byte(path, static_cast<std::streamoff>(data_offset(path, "state/x") + 777));
  const std::string message = open_error(path);
  CHECK(message.find(path.string()) != std::string::npos);
  CHECK(message.find("dataset 'state/x'") != std::string::npos);
  CHECK(message.find("corrupted") != std::string::npos);
}

TEST_CASE("a truncated file, a non-HDF5 file and foreign artifacts each get their own message") {
  TempDir dir;
  const fs::path path = dir.path / "a.h5";
  write_sample(path);
  const auto size = fs::file_size(path);

  SUBCASE("truncated") {
    fs::resize_file(path, size / 2);
    CHECK(open_error(path).find("truncated") != std::string::npos);
  }
  SUBCASE("not HDF5") {
    std::ofstream(path, std::ios::trunc) << "seed: 1\nthis is YAML, not HDF5\n";
    CHECK(open_error(path).find("not an HDF5 file") != std::string::npos);
  }
  SUBCASE("empty") {
    std::ofstream(path, std::ios::trunc).close();
    CHECK(open_error(path).find("empty file") != std::string::npos);
  }
  SUBCASE("missing") {
    CHECK(open_error(dir.path / "none.h5").find("no such artifact") != std::string::npos);
  }
  SUBCASE("another format") {
    write_sample(path, {"gsr.other", 3});
    const std::string message = open_error(path);
    CHECK(message.find("wrong kind of artifact") != std::string::npos);
    CHECK(message.find("'gsr.other'") != std::string::npos);
    CHECK(message.find("'gsr.test'") != std::string::npos);
  }
  SUBCASE("another version") {
    write_sample(path, {"gsr.test", 2});
    const std::string message = open_error(path);
    CHECK(message.find("unsupported format version") != std::string::npos);
    CHECK(message.find("got 2, expected 3") != std::string::npos);
  }
  SUBCASE("an HDF5 file that is not an artifact") {
    hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    H5Fclose(file);
    CHECK(open_error(path).find("not a pipeline artifact") != std::string::npos);
  }
}

TEST_CASE("an altered root attribute is caught by content_sha256") {
  TempDir dir;
  const fs::path path = dir.path / "a.h5";
  write_sample(path);
  hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  H5Adelete(file, "note");
  gsr::artifact::write_string_attribute(file, "note", "HELLO");
  H5Fclose(file);
  CHECK(open_error(path).find("content_sha256 mismatch") != std::string::npos);
}

TEST_CASE("attributes that hold arrays and datasets larger than the file are refused before they are read") {
  TempDir dir;
  const fs::path path = dir.path / "a.h5";
  write_sample(path);
  SUBCASE("an integer array where one integer is expected") {
    hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    H5Adelete(file, "format_version");
    const hsize_t n = 7000;
    hid_t space = H5Screate_simple(1, &n, nullptr);
    hid_t a = H5Acreate2(file, "format_version", H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT);
    std::vector<std::int64_t> values(n, 3);
    H5Awrite(a, H5T_NATIVE_INT64, values.data());
    H5Aclose(a);
    H5Sclose(space);
    H5Fclose(file);
    const std::string message = open_error(path);
    CHECK(message.find("7000 values where one is expected") != std::string::npos);
    CHECK(message.find(path.string()) != std::string::npos);
  }
  SUBCASE("a string array where one string is expected") {
    hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    H5Adelete(file, "format");
    const hsize_t n = 4000;
    hid_t space = H5Screate_simple(1, &n, nullptr);
    hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 16);
    hid_t a = H5Acreate2(file, "format", type, space, H5P_DEFAULT, H5P_DEFAULT);
    std::vector<char> text(n * 16, 'x');
    H5Awrite(a, type, text.data());
    H5Aclose(a);
    H5Tclose(type);
    H5Sclose(space);
    H5Fclose(file);
    CHECK(open_error(path).find("4000 values where one is expected") != std::string::npos);
  }
  SUBCASE("a dataset of 2^28 values declared in a small file") {
    declare_huge_dataset(path);
    const std::string message = open_error(path);
    CHECK(message.find("declares more values than the file") != std::string::npos);
    CHECK(message.find("dataset 'huge'") != std::string::npos);
  }
  SUBCASE("the same in a sparse file as large as the dataset: refused before gigabytes are read") {
    declare_huge_dataset(path);
    fs::resize_file(path, (std::uintmax_t{1} << 31) + (std::uintmax_t{1} << 20));  // a hole, no blocks
    struct stat status {};
    REQUIRE(::stat(path.c_str(), &status) == 0);
    if (std::uint64_t(status.st_blocks) * 512 > (std::uint64_t{1} << 24)) {
      MESSAGE("this filesystem stores no holes: nothing to test");
      return;
    }
    const std::string message = open_error(path);
    CHECK(message.find("sparse file") != std::string::npos);
    CHECK(message.find("dataset 'huge'") != std::string::npos);
  }
}

TEST_CASE("a text attribute that names files must be one of its allowed values") {
  TempDir dir;
  const fs::path path = dir.path / "a.h5";
  ArtifactWriter out(path, kType, {.stage = "test", .parameters = "a: 1\n", .seed = 1});
  out.attribute("preparation", std::string("../../outside"));
  out.commit();
  const ArtifactReader in = ArtifactReader::open(path, kType);
  try {
    in.choice("preparation", {"rain-like", "grain-by-grain"});
    FAIL("an unknown preparation was accepted");
  } catch (const gsr::Error& e) {
    CHECK(e.exit_code() == 2);
    CHECK(std::string(e.what()).find("preparation") != std::string::npos);
    CHECK(std::string(e.what()).find("'../../outside'") != std::string::npos);
  }
}

TEST_CASE("a write interrupted midway leaves no file at the final name and no temporary") {
  TempDir dir;
  const fs::path path = dir.path / "sub" / "out.h5";
  SUBCASE("the caller throws between datasets") {
    CHECK_THROWS_AS(
        [&] {
          ArtifactWriter out(path, kType, {.stage = "test"});
          out.write<double>("a", std::vector<double>(100, 1.0), "1", "a");
          REQUIRE(fs::exists(fs::path(path).concat(".tmp")));  // the write is really under way
          throw std::runtime_error("interrupted");
        }(),
        std::runtime_error);
  }
  SUBCASE("the writer itself throws (shape does not match the data)") {
    CHECK_THROWS_AS(
        [&] {
          ArtifactWriter out(path, kType, {.stage = "test"});
          out.write<double>("a", std::vector<double>(100, 1.0), "1", "a");
          const std::vector<double> six(6, 0.0);
          out.write<double>("b", std::span<const double>(six), {4, 2}, "1", "b");
        }(),
        gsr::Error);
  }
  CHECK_FALSE(fs::exists(path));
  CHECK_FALSE(fs::exists(fs::path(path).concat(".tmp")));
}

TEST_CASE("an existing artifact survives a failed rewrite") {
  TempDir dir;
  const fs::path path = dir.path / "a.h5";
  write_sample(path);
  const std::string before = gsr::sha256_file_hex(path);
  try {
    ArtifactWriter out(path, kType, {.stage = "test"});
    out.write<double>("a", std::vector<double>(10, 2.0), "1", "a");
    throw std::runtime_error("interrupted");
  } catch (const std::runtime_error&) {
  }
  CHECK(gsr::sha256_file_hex(path) == before);
}
