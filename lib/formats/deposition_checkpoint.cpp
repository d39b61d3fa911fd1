#include "formats/deposition_checkpoint.hpp"

#include "artifact/types.hpp"
#include "core/error.hpp"
#include "core/params.hpp"
#include "formats/engine_artifact.hpp"

namespace gsr::prep {
namespace {

const char* const kHeldForce[3] = {"held/force_x", "held/force_y", "held/torque_over_radius"};

}  // namespace

void write_deposition_state(artifact::ArtifactWriter& out, const DepositionState& s) {
  out.attribute("placed", s.placed);
  out.attribute("disc_steps", s.disc_steps);
  out.attribute("releases", s.pile.releases);
  out.attribute("wakes", s.pile.wakes);
  dem::write_snapshot(out, s.pile.pile);
  dem::write_random_stream(out, "deposition/positions", RandomStream::from_state(s.positions));
  if (s.pile.held.empty()) return;  // the exact procedure: no held grains
  out.write<std::uint8_t>("held/flags", s.pile.held, "1", "1 = held at rest (prep/held_pile.hpp)");
  for (int c = 0; c < 3; ++c)
    out.write<double>(kHeldForce[c], s.pile.held_force[static_cast<std::size_t>(c)], "force",
                      "the load the disc was held under (0: never held)");
}

DepositionState read_deposition_state(const artifact::ArtifactReader& in) {
  DepositionState s;
  s.placed = in.integer("placed");
  s.disc_steps = in.unsigned_integer("disc_steps");
  s.pile.releases = in.unsigned_integer("releases");
  s.pile.wakes = in.unsigned_integer("wakes");
  s.pile.pile = dem::read_snapshot(in);
  s.positions = dem::read_random_stream(in, "deposition/positions").state();
  const std::size_t n = s.pile.pile.radius.size();
  if (static_cast<std::uint64_t>(s.placed) > n)
    throw Error::input("more grains placed than the pile has discs",
                       {.file = in.path().string(), .key = "attribute 'placed'", .value = std::to_string(s.placed),
                        .expected = "at most " + std::to_string(n) + " (dataset 'engine/radius')"});
  if (!in.has("held/flags")) return s;
  s.pile.held = in.uint8s("held/flags");
  for (int c = 0; c < 3; ++c) s.pile.held_force[static_cast<std::size_t>(c)] = in.doubles(kHeldForce[c]);
  return s;
}

namespace {

std::string where(const DepositionState& s) {
  return std::to_string(s.placed) + " grains placed, step " + std::to_string(s.pile.pile.step);
}

}  // namespace

DepositionCheckpointFile::DepositionCheckpointFile(std::filesystem::path path, const PrepareParams& params,
                                                   std::int64_t sample, std::uint64_t seed,
                                                   std::chrono::steady_clock::duration interval)
    : StateCheckpointFile(formats::CheckpointFile(std::move(path), artifact::kDepositionCheckpointType,
                                                  {.stage = "prepare", .parameters = params::canonical_text(params),
                                                   .seed = seed},
                                                  {{"preparation", params.preparation, ""}, {"sample", sample, ""}},
                                                  interval, "the deposition starts from its first grain"),
                          read_deposition_state, write_deposition_state, where) {}

}  // namespace gsr::prep
