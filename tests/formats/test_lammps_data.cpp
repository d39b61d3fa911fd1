// The reader of LAMMPS data files (formats/lammps_data.hpp) on the reference scene's files
// (../shared/bench/lammps/data; a test whose file is absent says so and passes), its error
// messages, and a short run of the engine on what it read.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "dem/engine.hpp"
#include "formats/lammps_data.hpp"

using namespace gsr::dem;

namespace {
std::string data_file(const char* name) {
  return std::string(GSR_SOURCE_DIR) + "/../shared/bench/lammps/data/" + name;
}
}  // namespace

TEST_CASE("Reading the LAMMPS data file of the N=900 rain-like start") {
  const std::string path = data_file("rl_N900_s1.data");
  if (!std::filesystem::exists(path)) {
    MESSAGE("skipped: " << path << " is absent");
    return;
  }
  const LammpsData d = read_lammps_data(path);
  CHECK(d.count_type(1) == 900);
  CHECK(d.count_type(2) == 60);
  CHECK(d.xhi - d.xlo == doctest::Approx(89.0007225693).epsilon(1e-12));
  CHECK(d.id.front() == 1);
  CHECK(d.id.back() == 960);
  CHECK(d.vx[0] == 0.040608152);  // first Velocities line
  const Packing p = d.packing();
  CHECK(p.size() == 960);
  CHECK(p.radius[0] == 0.5 * 1.54879876139);
  const DeckParams deck = lammps_deck_params(p);
  // bench/lammps/README.md: N=900: kn = 18575.3, dt = 2.889e-4.
  CHECK(deck.k_n == doctest::Approx(18575.3).epsilon(1e-5));
  CHECK(deck.dt == doctest::Approx(2.889e-4).epsilon(1e-3));
  // The file runs: a short free fall under the deck's law.
  EngineParams e;
  e.contact = deck.contact;
  e.dt = deck.dt;
  Engine eng(p, e);
  eng.run(200);
  CHECK(eng.vy(0) < d.vy[0]);  // gravity acts on mobile discs
  CHECK(eng.vy(959) == 0.0);   // fixed discs do not move
}

TEST_CASE("LAMMPS data reader errors name the file and the line") {
  const auto dir = std::filesystem::temp_directory_path() / "gsr_dem_test";
  std::filesystem::create_directories(dir);
  const auto path = (dir / "bad.data").string();
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("title\n\n2 atoms\n0 10 xlo xhi\n0 10 ylo yhi\n\nAtoms # sphere\n\n"
               "1 1 1.0 1.0 1.0 2.0 0.0\n2 1 1.0 1.0 abc 2.0 0.0\n", f);
    std::fclose(f);
  }
  try {
    read_lammps_data(path);
    FAIL("bad number accepted");
  } catch (const gsr::Error& err) {
    CHECK(err.context().file == path);
    CHECK(err.context().key == "line 10");
    CHECK(err.context().value == "abc");
  }
  CHECK_THROWS_AS(read_lammps_data((dir / "absent.data").string()), gsr::Error);
}

TEST_CASE("The settled N=900 LAMMPS packing is read with image flags") {
  const std::string path = data_file("settled_N900.data");
  if (!std::filesystem::exists(path)) {
    MESSAGE("skipped: " << path << " is absent");
    return;
  }
  const LammpsData d = read_lammps_data(path);
  CHECK(d.count_type(1) == 900);
  CHECK(d.count_type(2) == 60);
}

