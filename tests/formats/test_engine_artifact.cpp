// Exact continuation through a checkpoint artifact: N steps straight = N/2 steps, the
// full state written to an HDF5 artifact, read back into a fresh engine, N/2 steps; for
// the default law and for the trapezoid tangential spring, whose switch is in the model
// and whose per-contact v_t(t) is in the engine state only when chosen.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>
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

// A checkpoint with the model: its parameters and the engine state.
void save_model(const fs::path& path, const EngineParams& params, const EngineSnapshot& snapshot) {
  gsr::artifact::ArtifactWriter out(path, kCheckpoint, {.stage = "test"});
  write_engine_params(out, params);
  write_snapshot(out, snapshot);
  out.commit();
}
}  // namespace

TEST_CASE("N steps = N/2 + checkpoint artifact + restart + N/2, bit for bit") {
  const Packing p = test::grid_packing(120, 16.0, 2.02, 2.1, 1.0, 11);
  for (Scheme s : {Scheme::gear4, Scheme::velocity_verlet}) {
    CAPTURE(int(s));
    EngineParams e = test::paper_params(p);
    e.scheme = s;
    auto [n, straight, first] = test::split_run(p, e);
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

TEST_CASE("trapezoid spring: N steps = N/2 + checkpoint artifact + restart + N/2, bit for bit") {
  const Packing p = test::grid_packing(120, 16.0, 2.02, 2.1, 1.0, 11);
  for (Scheme s : {Scheme::gear4, Scheme::velocity_verlet}) {
    CAPTURE(int(s));
    EngineParams e = test::paper_params(p);
    e.scheme = s;
    e.contact.tangential_spring = TangentialSpring::trapezoid;
    auto [n, straight, first] = test::split_run(p, e);
    REQUIRE(first.touching_contacts() > 100);
    REQUIRE(first.sliding_contacts() > 0);
    std::size_t with_vt = 0;
    for (const ContactRecord& c : first.pairs()) with_vt += c.touching && c.vt_previous != 0.0;
    REQUIRE(with_vt > 100);

    const fs::path path = temp_file("trapezoid.h5");
    save_model(path, e, first.snapshot());
    const auto in = gsr::artifact::ArtifactReader::open(path, kCheckpoint);
    CHECK(in.has("engine/pairs/vt_previous"));
    CHECK(in.text("model.tangential_spring") == "trapezoid");  // the part by name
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

TEST_CASE("the default law writes neither its parts nor v_t(t), and reads back as rectangle") {
  const Packing p = test::grid_packing(120, 16.0, 2.02, 2.1, 1.0, 11);
  const EngineParams e = test::paper_params(p);
  Engine engine(p, e);
  engine.run(8000);
  REQUIRE(engine.touching_contacts() > 10);
  for (const ContactRecord& c : engine.pairs()) CHECK(c.vt_previous == 0.0);
  const fs::path path = temp_file("rect.h5");
  save_model(path, e, engine.snapshot());
  const auto in = gsr::artifact::ArtifactReader::open(path, kCheckpoint);
  CHECK(!in.has("engine/pairs/vt_previous"));
  for (const char* part : {"model.tangential_spring", "model.normal_law", "model.tangential_law"})
    CHECK(!in.attributes().contains(part));  // the defaults: absent
  CHECK(in.uint8s("model/switches").size() == 6);  // the default law's six switches, unchanged
  CHECK(read_engine_params(in).contact.tangential_spring == TangentialSpring::rectangle);
  CHECK(test::same_state(engine.snapshot(), read_snapshot(in)));
  fs::remove(path);
}

TEST_CASE("a part of the law stored by name; an unknown name is refused with the attribute named") {
  const Packing p = test::grid_packing(30, 10.0, 2.02, 2.1, 0.5, 3);
  EngineParams e = test::paper_params(p);
  e.contact.normal_law = 1;
  {
    const fs::path path = temp_file("named.h5");
    save_model(path, e, Engine(p, e).snapshot());
    const auto in = gsr::artifact::ArtifactReader::open(path, kCheckpoint);
    CHECK(in.text("model.normal_law") == std::string(normal_law_name(1)));
    CHECK(read_engine_params(in).contact.normal_law == 1);
    fs::remove(path);
  }
  for (const char* attribute : {"model.tangential_spring", "model.normal_law", "model.tangential_law"}) {
    CAPTURE(attribute);
    const fs::path path = temp_file("bad.h5");
    {
      gsr::artifact::ArtifactWriter out(path, kCheckpoint, {.stage = "test"});
      write_engine_params(out, test::paper_params(p));
      out.attribute(attribute, std::string("hookean"));
      out.commit();
    }
    const auto in = gsr::artifact::ArtifactReader::open(path, kCheckpoint);
    CHECK_THROWS_WITH(read_engine_params(in), doctest::Contains(attribute));
    CHECK_THROWS_WITH(read_engine_params(in), doctest::Contains("hookean"));
    fs::remove(path);
  }
}

namespace {
// A model whose switches are the given bytes, named by `description`; its numbers those
// of `params` (written first under "draft/", then copied).
fs::path model_with_switches(const char* name, const EngineParams& params, const std::vector<std::uint8_t>& bytes,
                             const std::string& description) {
  const fs::path draft = temp_file("draft.h5");
  {
    gsr::artifact::ArtifactWriter out(draft, kCheckpoint, {.stage = "test"});
    write_engine_params(out, params, "draft");
    out.commit();
  }
  const auto in = gsr::artifact::ArtifactReader::open(draft, kCheckpoint);
  const fs::path path = temp_file(name);
  gsr::artifact::ArtifactWriter out(path, kCheckpoint, {.stage = "test"});
  for (const std::string& d : in.dataset_names())
    if (d.rfind("draft/", 0) == 0 && d != "draft/switches")
      out.write<double>("model/" + d.substr(6), in.doubles(d), in.info(d).units, in.info(d).description);
  out.write<std::uint8_t>("model/switches", bytes, "1", description);
  out.commit();
  fs::remove(draft);
  return path;
}
}  // namespace

TEST_CASE("the model's switches are read by their names, wherever they stand") {
  const Packing p = test::grid_packing(30, 10.0, 2.02, 2.1, 0.5, 3);
  const EngineParams defaults = test::paper_params(p);
  const auto read = [](const fs::path& path) {
    return read_engine_params(gsr::artifact::ArtifactReader::open(path, kCheckpoint));
  };

  // As written: the names in the description, in visiting order.
  EngineParams e = defaults;
  e.contact.lever = LeverArm::radius;
  e.contact.clip_normal = false;
  {
    const fs::path path = temp_file("switches.h5");
    save_model(path, e, Engine(p, e).snapshot());
    const EngineParams back = read(path);
    CHECK(back.contact.lever == LeverArm::radius);
    CHECK(!back.contact.clip_normal);
    CHECK(back.contact.coulomb == defaults.contact.coulomb);
    fs::remove(path);
  }
  // The same switches in another order, one without a note: the same model.
  {
    const fs::path path = model_with_switches("shuffled.h5", defaults, {1, 0, 1, 0, 0, 0},
                                              "lever_arm (0 R - delta/2, 1 R), verlet_velocity, scheme (0 Gear, 1 "
                                              "velocity Verlet), clip_normal, coulomb_normal, damping_model");
    const EngineParams back = read(path);
    CHECK(back.contact.lever == LeverArm::radius);
    CHECK(back.verlet_velocity == VerletVelocity::extrapolated);
    CHECK(back.scheme == Scheme::velocity_verlet);
    CHECK(!back.contact.clip_normal);
    CHECK(back.contact.coulomb == CoulombNormal::total);
    CHECK(back.contact.damping == DampingModel::pair_ratio);
    fs::remove(path);
  }
  // A switch the file does not name keeps its default (a model from before the switch).
  {
    const fs::path path = model_with_switches("older.h5", defaults, {0, 1}, "damping_model, lever_arm");
    const EngineParams back = read(path);
    CHECK(back.contact.lever == LeverArm::radius);
    CHECK(back.contact.clip_normal == defaults.contact.clip_normal);
    CHECK(back.scheme == defaults.scheme);
    fs::remove(path);
  }
  // Refused, each with the dataset and the offending name or value.
  const std::vector<std::pair<std::vector<std::uint8_t>, std::string>> bad = {
      {{0, 0}, "damping_model, rolling_friction"},   // a switch the model does not have
      {{0, 0}, "clip_normal, clip_normal"},          // named twice
      {{0, 7}, "damping_model, lever_arm (0, 1)"},   // a value past the switch's choices
      {{0, 0, 0}, "damping_model, lever_arm (0, 1)"},  // more bytes than names
  };
  for (const auto& item : bad) {
    const std::vector<std::uint8_t>& bytes = item.first;
    const std::string& description = item.second;
    CAPTURE(description);
    const fs::path path = model_with_switches("bad-switches.h5", defaults, bytes, description);
    CHECK_THROWS_WITH(read(path), doctest::Contains("model/switches"));
    try {
      read(path);
    } catch (const gsr::Error& err) {
      CHECK(err.kind() == gsr::ErrorKind::bad_input);
    }
    fs::remove(path);
  }
}
