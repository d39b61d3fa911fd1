// Random numbers that are bit-exact on every machine and compiler.
//
// std:: distributions are implementation-defined, so the mapping from bits to numbers is
// ours: xoshiro256** (Blackman & Vigna) for the stream, SplitMix64 to expand a 64-bit
// seed into its state, and each stream's seed derived from the workflow seed and a path
// of names (preparation, sample, purpose) through SHA-256, so streams are independent
// and adding a stream never shifts another.
#pragma once

#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

namespace gsr {

// One step of SplitMix64: advances `state` and returns the next output.
std::uint64_t splitmix64_next(std::uint64_t& state);

// Seed of the stream named by `path` under `master`: the first 8 bytes (big-endian) of
// SHA-256("<master>/<path[0]>/<path[1]>/..."). Example: derive_seed(7, {"rain-like",
// "sample-03", "initial-velocities"}).
std::uint64_t derive_seed(std::uint64_t master, std::initializer_list<std::string_view> path);

class RandomStream {
 public:
  using State = std::array<std::uint64_t, 4>;

  explicit RandomStream(std::uint64_t seed);
  static RandomStream from_state(const State& state);

  std::uint64_t next_u64();
  // Uniform in [0, 1): the top 53 bits, exactly representable.
  double uniform01();
  // Uniform in [low, high).
  double uniform(double low, double high);
  // Uniform integer in [0, n), unbiased (rejection of the short last interval); n > 0.
  std::uint64_t uniform_index(std::uint64_t n);
  // Standard normal deviate (Marsaglia's polar method, log from SLEEF).
  double normal();

  // The whole state, for checkpoints: from_state(state()) continues the same sequence.
  const State& state() const { return s_; }

 private:
  RandomStream() = default;
  State s_{};
};

}  // namespace gsr
