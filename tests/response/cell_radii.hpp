// Radii uniform in [0.5, 1] from a seeded stream: the discs of the periodic-cell tests.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/rng.hpp"

namespace gsr::test {

inline std::vector<double> cell_radii(std::size_t n, std::uint64_t seed) {
  RandomStream rng(seed);
  std::vector<double> r;
  for (std::size_t i = 0; i < n; ++i) r.push_back(rng.uniform(0.5, 1.0));
  return r;
}

}  // namespace gsr::test
