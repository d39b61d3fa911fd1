// The registry of preparation protocols (prep/protocols.hpp).
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "core/error.hpp"
#include "prep/protocols.hpp"

using namespace gsr;

TEST_CASE("protocols: one protocol for every preparation name a workflow accepts, and no other") {
  std::vector<std::string> names;
  for (const prep::Protocol& p : prep::protocols()) names.push_back(p.name);
  CHECK(names == kPreparations);
}

TEST_CASE("protocols: an unknown name or a missing section is an input error naming the key") {
  PrepareParams p;
  p.grains.count = 10;
  p.preparation = "snow-like";
  try {
    prep::protocol_for(p, "params.yaml");
    FAIL("no error for an unknown protocol");
  } catch (const Error& e) {
    CHECK(e.exit_code() == 2);
    CHECK(e.context().key == "preparation");
    CHECK(e.context().value == "snow-like");
    CHECK(std::string(e.what()).find("no preparation protocol") != std::string::npos);
  }
  p.preparation = "grain-by-grain";  // without its section
  try {
    prep::protocol_for(p, "params.yaml");
    FAIL("no error for a missing section");
  } catch (const Error& e) {
    CHECK(e.exit_code() == 2);
    CHECK(e.context().key == "grain_by_grain");
  }
  p.grain_by_grain = GrainByGrainParams{};
  CHECK(prep::protocol_for(p, "params.yaml").name == "grain-by-grain");
}

TEST_CASE("protocols: the rain-like protocol hands on the grid start, without steps of its own") {
  PrepareParams p;
  p.seed = 7;
  p.grains.count = 60;
  p.preparation = "rain-like";
  p.rain_like = RainLikeParams{};
  const prep::Protocol& rl = prep::protocol_for(p, "params.yaml");
  CHECK(rl.progress_units(p).total == 0);
  const prep::Deposit d = rl.run(p, 1, {}, {});
  CHECK(d.steps == 0);
  CHECK(d.cost_note.empty());
  std::size_t mobile = 0;
  for (auto f : d.snapshot.fixed) mobile += f ? 0 : 1;
  CHECK(mobile == 60);
}
