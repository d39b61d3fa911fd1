#include <doctest/doctest.h>

#include <cmath>

#include "report/packing_table.hpp"

TEST_CASE("report: mean and standard error over samples") {
  const auto m = gsr::report::mean_error({1.0, 2.0, 3.0, 4.0});
  CHECK(m.mean == 2.5);
  // sample standard deviation sqrt(5/3), divided by sqrt(4)
  CHECK(m.error == doctest::Approx(std::sqrt(5.0 / 3.0) / 2.0).epsilon(1e-15));
  CHECK(gsr::report::mean_error({7.0}).error == 0.0);
  CHECK(gsr::report::mean_error({}).mean == 0.0);
}
