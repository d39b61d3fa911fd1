// parallel_for runs every task once on any thread count and passes on the first failure.
#include <doctest/doctest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "core/parallel.hpp"

TEST_CASE("parallel_for: every task once, whatever the thread count") {
  for (unsigned threads : {0u, 1u, 2u, 7u}) {
    std::vector<std::atomic<int>> runs(50);
    gsr::parallel_for(runs.size(), threads, [&](std::size_t k) { ++runs[k]; });
    for (const auto& r : runs) CHECK(r == 1);
  }
  gsr::parallel_for(0, 2, [](std::size_t) { FAIL("no task expected"); });
}

TEST_CASE("parallel_for: a task's exception reaches the caller, and no task starts after it") {
  std::atomic<int> started{0};
  CHECK_THROWS_AS(gsr::parallel_for(1000, 1, [&](std::size_t k) {
                    ++started;
                    if (k == 3) throw std::runtime_error("task 3");
                  }),
                  std::runtime_error);
  CHECK(started == 4);
}
