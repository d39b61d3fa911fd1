// A deposition's checkpoint file: a run resumed from the file ends in the bits of the run
// never interrupted; a checkpoint of other parameters or another sample is not used; a file
// that is not a checkpoint, or a resealed edit of one that the pile contradicts, is refused
// as bad input and left as it is.
#include <doctest/doctest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "core/error.hpp"
#include "formats/deposition_checkpoint.hpp"
#include "helpers.hpp"
#include "support/artifact_copy.hpp"

using namespace gsr;
namespace fs = std::filesystem;

namespace {

PrepareParams held_deposition() {
  PrepareParams p;
  p.seed = 3;
  p.preparation = "grain-by-grain";
  p.grains.count = 80;
  p.grain_by_grain = GrainByGrainParams{};
  p.grain_by_grain->hold = HoldParams{.depth_over_d_max = 2.0, .release_force_change = 1.0};
  return p;
}

fs::path temp_file(const char* name) {
  return fs::temp_directory_path() / (std::string("gsr-deposition-") + std::to_string(::getpid()) + "-" + name);
}

}  // namespace

TEST_CASE("deposition checkpoint file: resumed from it, the same bits; of other parameters, not used") {
  const PrepareParams params = held_deposition();
  const fs::path path = temp_file("checkpoint.h5");
  fs::remove(path);
  const prep::GrainByGrainResult plain = prep::grain_by_grain(params, 1);
  {  // the first run saves once, after its 40th grain, and is then as if cut short
    prep::DepositionCheckpointFile file(path, params, 1, 99, std::chrono::seconds(0));
    CHECK_FALSE(file.resumes());
    prep::DepositionCheckpoints hooks = file.checkpoints();
    std::int64_t asked = 0;
    hooks.due = [&] { return ++asked == 39; };
    prep::grain_by_grain(params, 1, {}, hooks);
  }
  REQUIRE(fs::exists(path));
  {
    prep::DepositionCheckpointFile file(path, params, 1, 99, std::chrono::hours(1));
    REQUIRE(file.resumes());
    CHECK(file.note().find("40 grains placed") != std::string::npos);
    const prep::GrainByGrainResult resumed = prep::grain_by_grain(params, 1, {}, file.checkpoints());
    CHECK(dem::test::same_state(resumed.snapshot, plain.snapshot));
    CHECK(resumed.disc_steps == plain.disc_steps);
    CHECK(resumed.releases == plain.releases);
  }
  PrepareParams other = params;
  other.seed = 4;
  prep::DepositionCheckpointFile other_seed(path, other, 1, 99, std::chrono::hours(1));
  CHECK_FALSE(other_seed.resumes());
  CHECK(other_seed.note().find("other parameters") != std::string::npos);
  prep::DepositionCheckpointFile other_sample(path, params, 2, 99, std::chrono::hours(1));
  CHECK_FALSE(other_sample.resumes());
  CHECK(other_sample.note().find("sample 1") != std::string::npos);
  other_sample.remove();
  CHECK_FALSE(fs::exists(path));
}

TEST_CASE("deposition checkpoint file: a file that is not a checkpoint is bad input, left as it is") {
  const fs::path path = temp_file("not-a-checkpoint.h5");
  std::ofstream(path) << "not HDF5\n";
  try {
    prep::DepositionCheckpointFile file(path, held_deposition(), 1, 99, std::chrono::hours(1));
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.kind() == ErrorKind::bad_input);
    CHECK(std::string(e.what()).find(path.string()) != std::string::npos);
  }
  CHECK(fs::file_size(path) == 9);
  fs::remove(path);
}

TEST_CASE("deposition checkpoint file: resealed edits the pile contradicts are refused, naming what") {
  const PrepareParams params = held_deposition();
  const fs::path path = temp_file("edited.h5");
  fs::remove(path);
  {
    prep::DepositionCheckpointFile file(path, params, 1, 99, std::chrono::seconds(0));
    prep::DepositionCheckpoints hooks = file.checkpoints();
    std::int64_t asked = 0;
    hooks.due = [&] { return ++asked == 39; };
    prep::grain_by_grain(params, 1, {}, hooks);
  }
  const test_support::ArtifactCopy saved = test_support::read_copy(path);
  const auto refused = [&](const test_support::ArtifactCopy& edit, const std::string& named) {
    test_support::write_copy(edit, path);
    try {
      prep::DepositionCheckpointFile file(path, params, 1, 99, std::chrono::hours(1));
      return false;
    } catch (const Error& e) {
      CAPTURE(e.what());
      return e.kind() == ErrorKind::bad_input && std::string(e.what()).find(named) != std::string::npos;
    }
  };
  test_support::ArtifactCopy more_placed = saved;
  for (auto& [name, value] : more_placed.attributes)
    if (name == "placed") value = std::get<std::int64_t>(value) + 1;
  CHECK(refused(more_placed, "attribute 'placed'"));
  test_support::ArtifactCopy bottom_held = saved;
  for (auto& d : bottom_held.datasets)
    if (d.name == "held/flags") std::get<std::vector<std::uint8_t>>(d.values)[0] = 1;  // disc 0: the bottom line's
  CHECK(refused(bottom_held, "dataset 'held/flags' element 0"));
  test_support::write_copy(saved, path);  // the unedited copy is a sound checkpoint
  CHECK(prep::DepositionCheckpointFile(path, params, 1, 99, std::chrono::hours(1)).resumes());
  fs::remove(path);
}
