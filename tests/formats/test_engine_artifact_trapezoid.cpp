// The trapezoid tangential spring through artifacts: its switch in the model only when
// chosen (the default law's model keeps its datasets), its per-contact v_t(t) in the
// engine state, and exact continuation: N steps straight = N/2 steps, checkpoint artifact,
// restart, N/2 steps.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <unistd.h>

#include "formats/engine_artifact.hpp"
#include "helpers.hpp"

using namespace gsr::dem;
namespace fs = std::filesystem;

namespace {
const gsr::artifact::ArtifactType kCheckpoint{"gsr.test-checkpoint", 1};

fs::path temp_file(const char* name) {
  return fs::temp_directory_path() / (std::string("gsr-trapezoid-") + std::to_string(::getpid()) + "-" + name);
}

bool has_dataset(const gsr::artifact::ArtifactReader& in, const std::string& name) {
  const auto names = in.dataset_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}
}  // namespace

TEST_CASE("trapezoid spring: N steps = N/2 + checkpoint artifact + restart + N/2, bit for bit") {
  const Packing p = test::grid_packing(120, 16.0, 2.02, 2.1, 1.0, 11);
  for (Scheme s : {Scheme::gear4, Scheme::velocity_verlet}) {
    CAPTURE(int(s));
    EngineParams e = test::paper_params(p);
    e.scheme = s;
    e.contact.tangential_spring = TangentialSpring::trapezoid;
    Engine base(p, e);
    base.run(20000);
    const std::size_t n = 3000;
    Engine straight = base;
    straight.run(n);

    Engine first = base;
    first.run(n / 2);
    REQUIRE(first.touching_contacts() > 100);
    REQUIRE(first.sliding_contacts() > 0);
    std::size_t with_vt = 0;
    for (const ContactRecord& c : first.pairs()) with_vt += c.touching && c.vt_previous != 0.0;
    REQUIRE(with_vt > 100);

    const fs::path path = temp_file("a.h5");
    {
      gsr::artifact::ArtifactWriter out(path, kCheckpoint, {.stage = "test"});
      write_engine_params(out, e);
      write_snapshot(out, first.snapshot());
      out.commit();
    }
    const auto in = gsr::artifact::ArtifactReader::open(path, kCheckpoint);
    CHECK(has_dataset(in, "engine/pairs/vt_previous"));
    CHECK(has_dataset(in, "model/tangential_spring"));
    const EngineParams back = read_engine_params(in);
    CHECK(back.contact.tangential_spring == TangentialSpring::trapezoid);
    Engine restarted(read_snapshot(in), back);
    restarted.run(n - n / 2);
    CHECK(test::same_state(straight.snapshot(), restarted.snapshot()));

    // The rectangle law from the same start is another trajectory.
    EngineParams r = e;
    r.contact.tangential_spring = TangentialSpring::rectangle;
    Engine other(first.snapshot(), r);
    other.run(n - n / 2);
    CHECK(!test::same_state(straight.snapshot(), other.snapshot()));
    fs::remove(path);
  }
}

TEST_CASE("the default law writes neither the switch nor v_t(t), and reads back as rectangle") {
  const Packing p = test::grid_packing(120, 16.0, 2.02, 2.1, 1.0, 11);
  const EngineParams e = test::paper_params(p);
  Engine engine(p, e);
  engine.run(8000);
  REQUIRE(engine.touching_contacts() > 10);
  for (const ContactRecord& c : engine.pairs()) CHECK(c.vt_previous == 0.0);
  const fs::path path = temp_file("rect.h5");
  {
    gsr::artifact::ArtifactWriter out(path, kCheckpoint, {.stage = "test"});
    write_engine_params(out, e);
    write_snapshot(out, engine.snapshot());
    out.commit();
  }
  const auto in = gsr::artifact::ArtifactReader::open(path, kCheckpoint);
  CHECK(!has_dataset(in, "engine/pairs/vt_previous"));
  CHECK(!has_dataset(in, "model/tangential_spring"));
  CHECK(in.uint8s("model/switches").size() == 6);  // the default law's six switches, unchanged
  CHECK(read_engine_params(in).contact.tangential_spring == TangentialSpring::rectangle);
  CHECK(test::same_state(engine.snapshot(), read_snapshot(in)));
  fs::remove(path);
}

TEST_CASE("a model switch out of range is refused with the dataset named") {
  const Packing p = test::grid_packing(30, 10.0, 2.02, 2.1, 0.5, 3);
  const EngineParams e = test::paper_params(p);
  const fs::path path = temp_file("bad.h5");
  {
    gsr::artifact::ArtifactWriter out(path, kCheckpoint, {.stage = "test"});
    write_engine_params(out, e);
    out.write<std::uint8_t>("model/tangential_spring", std::vector<std::uint8_t>{2}, "1", "out of range");
    out.commit();
  }
  const auto in = gsr::artifact::ArtifactReader::open(path, kCheckpoint);
  CHECK_THROWS_WITH(read_engine_params(in), doctest::Contains("model/tangential_spring"));
  fs::remove(path);
}
