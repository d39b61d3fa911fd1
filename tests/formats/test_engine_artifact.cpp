// Exact continuation through a checkpoint artifact: N steps straight = N/2 steps, the
// full state written to an HDF5 artifact, read back into a fresh engine, N/2 steps.
#include <doctest/doctest.h>

#include <filesystem>
#include <unistd.h>

#include "core/error.hpp"
#include "core/sha256.hpp"
#include "formats/engine_artifact.hpp"
#include "helpers.hpp"

using namespace gsr::dem;
namespace fs = std::filesystem;

namespace {
const gsr::artifact::ArtifactType kCheckpoint{"gsr.test-checkpoint", 1};

fs::path temp_file(const char* name) {
  return fs::temp_directory_path() / (std::string("gsr-checkpoint-") + std::to_string(::getpid()) + "-" + name);
}

void save(const fs::path& path, const Engine& engine, const gsr::RandomStream& rng) {
  gsr::artifact::ArtifactWriter out(path, kCheckpoint, {.stage = "test"});
  write_snapshot(out, engine.snapshot());
  write_random_stream(out, "rng", rng);
  out.commit();
}
}  // namespace

TEST_CASE("N steps = N/2 + checkpoint artifact + restart + N/2, bit for bit") {
  const Packing p = test::grid_packing(120, 16.0, 2.02, 2.1, 1.0, 11);
  for (Scheme s : {Scheme::gear4, Scheme::velocity_verlet}) {
    CAPTURE(int(s));
    EngineParams e = test::paper_params(p);
    e.scheme = s;
    Engine base(p, e);
    base.run(20000);
    const std::size_t n = 3000;
    Engine straight = base;
    straight.run(n);

    Engine first = base;
    first.run(n / 2);
    REQUIRE(first.touching_contacts() > 100);
    REQUIRE(first.sliding_contacts() > 0);
    gsr::RandomStream rng(5);
    rng.next_u64();
    const fs::path a = temp_file("a.h5"), b = temp_file("b.h5");
    save(a, first, rng);
    save(b, first, rng);
    CHECK(gsr::sha256_file_hex(a) == gsr::sha256_file_hex(b));  // byte-identical checkpoints

    const auto in = gsr::artifact::ArtifactReader::open(a, kCheckpoint);
    Engine restarted(read_snapshot(in), e);
    gsr::RandomStream rng_back = read_random_stream(in, "rng");
    CHECK(rng_back.next_u64() == rng.next_u64());
    restarted.run(n - n / 2);
    CHECK(test::same_state(straight.snapshot(), restarted.snapshot()));
    fs::remove(a);
    fs::remove(b);
  }
}

TEST_CASE("a checkpoint with inconsistent engine datasets is refused with the dataset named") {
  const Packing p = test::grid_packing(30, 10.0, 2.02, 2.1, 0.5, 3);
  Engine engine(p, test::paper_params(p));
  engine.run(100);
  EngineSnapshot s = engine.snapshot();
  s.fx.pop_back();  // one force short
  const fs::path path = temp_file("bad.h5");
  {
    gsr::artifact::ArtifactWriter out(path, kCheckpoint, {.stage = "test"});
    write_snapshot(out, s);
    out.commit();
  }
  const auto in = gsr::artifact::ArtifactReader::open(path, kCheckpoint);
  CHECK_THROWS_WITH(read_snapshot(in), doctest::Contains("engine/force_x"));
  fs::remove(path);
}
