#include <doctest/doctest.h>

#include "pipeline/key_changes.hpp"

using gsr::pipeline::key_changes;

TEST_CASE("key changes of a parameter file: section paths, values, added and removed keys") {
  const std::string before = "seed: 2005\noverload:\n  ramp_steps: 10000\n  method: \"dynamic\"\n  dynamic_audit:\n"
                             "    load_points: 1\nequilibrium:\n  max_steps: 2000000\n";
  const std::string after = "seed: 2005\noverload:\n  ramp_steps: 20000\n  method: \"dynamic\"\n"
                            "equilibrium:\n  max_steps: 2000000\n  check_every_steps: 50\n";
  const auto changes = key_changes(before, after);
  REQUIRE(changes.size() == 3);
  CHECK(changes[0] == "overload.ramp_steps: 10000 -> 20000");
  CHECK(changes[1] == "equilibrium.check_every_steps: (absent) -> 50");
  CHECK(changes[2] == "overload.dynamic_audit.load_points: 1 -> (absent)");
  CHECK(key_changes(after, after).empty());
}
