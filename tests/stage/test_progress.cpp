#include <doctest/doctest.h>

#include "stage/log.hpp"
#include "stage/progress.hpp"

using gsr::stage::Progress;

TEST_CASE("progress text: count, percentage, rate, ETA and status") {
  const std::string line = Progress::format("equilibrate", 250, 1000, 10.0, "failing: (1) (5)", false);
  CHECK(line == "equilibrate 250/1000 (25.0%) 25/s ETA 30s failing: (1) (5)");
  const std::string bar = Progress::format("x", 500, 1000, 1.0, "", true);
  CHECK(bar.find("[############............]") != std::string::npos);
  CHECK(Progress::format("x", 100, 0, 125.0, "", false) == "x 100 0.8/s elapsed 2m05s");
  CHECK(Progress::format("x", 0, 10, 0.0, "", false).find("ETA ?") != std::string::npos);
  // A pile whose k-th grain costs k: a quarter of the grains is 1/16 of the work.
  CHECK(Progress::format("p", 250, 1000, 10.0, "", false, 2.0) == "p 250/1000 (25.0%) 25/s ETA 2m30s");
  CHECK(Progress::format("p", 1000, 1000, 10.0, "", false, 2.0).find("ETA 0s") != std::string::npos);
}

TEST_CASE("log levels parse, and an unknown one is bad input") {
  CHECK(gsr::stage::parse_log_level("debug") == gsr::stage::LogLevel::debug);
  CHECK_THROWS_WITH(gsr::stage::parse_log_level("loud"), doctest::Contains("--log-level"));
}
