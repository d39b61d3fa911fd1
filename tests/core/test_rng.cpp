// Random streams: fixed reference values (computed independently, see comments), which
// this binary also checks under GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA (CTest runs
// it a second time so: the `.no-fma` test).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/rng.hpp"

using gsr::RandomStream;

TEST_CASE("SplitMix64 reproduces the published sequence for seed 1234567") {
  // Reference values of the SplitMix64 reference implementation (Vigna), seed 1234567.
  std::uint64_t state = 1234567;
  const std::vector<std::uint64_t> expected = {6457827717110365317ULL, 3203168211198807973ULL,
                                               9817491932198370423ULL, 4593380528125082431ULL,
                                               16408922859458223821ULL};
  for (std::uint64_t value : expected) CHECK(gsr::splitmix64_next(state) == value);
}

TEST_CASE("xoshiro256** seeded by SplitMix64 reproduces reference values") {
  // Computed with an independent Python transcription of both algorithms.
  RandomStream rng(42);
  CHECK(rng.next_u64() == 1546998764402558742ULL);
  CHECK(rng.next_u64() == 6990951692964543102ULL);
  CHECK(rng.next_u64() == 12544586762248559009ULL);
  CHECK(rng.next_u64() == 17057574109182124193ULL);
  RandomStream far(42);
  for (int i = 0; i < 999; ++i) far.next_u64();
  CHECK(far.next_u64() == 10224724267483498856ULL);
}

TEST_CASE("uniform01 maps the top 53 bits exactly") {
  RandomStream rng(42);
  CHECK(rng.uniform01() == 0.08386297105988216);
  CHECK(rng.uniform01() == 0.3789802506626686);
  CHECK(rng.uniform01() == 0.6800434110281394);
  RandomStream bounds(7);
  for (int i = 0; i < 100000; ++i) {
    const double u = bounds.uniform01();
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
  }
}

TEST_CASE("uniform_index is in range and hits every value") {
  RandomStream rng(3);
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 7000; ++i) {
    const std::uint64_t k = rng.uniform_index(7);
    REQUIRE(k < 7);
    ++counts[k];
  }
  for (int c : counts) CHECK(c > 800);  // expected 1000 each; 800 is > 6 sigma away
}

TEST_CASE("normal deviates: fixed bits and plausible moments") {
  RandomStream rng(2005);
  // Regression values of this implementation (SLEEF log, so CPU-independent); they agree
  // bit for bit with a Python evaluation of the same polar method (math.log).
  const std::vector<double> expected = {-0x1.076c37236e97ap+1, -0x1.3901730363018p-1,
                                        -0x1.25d8f2c4b556p-4, -0x1.684ed9fa79a38p+0};
  for (double value : expected) CHECK(rng.normal() == value);

  RandomStream many(11);
  double sum = 0.0, sum_sq = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = many.normal();
    sum += z;
    sum_sq += z * z;
  }
  CHECK(std::fabs(sum / n) < 0.01);              // standard error 0.0022
  CHECK(std::fabs(sum_sq / n - 1.0) < 0.015);    // standard error 0.0032
}

TEST_CASE("derive_seed: SHA-256 of the stream path; distinct paths give distinct seeds") {
  // Python: int(hashlib.sha256(b"2005/rain-like/s01/initial-velocities").hexdigest()[:16], 16)
  CHECK(gsr::derive_seed(2005, {"rain-like", "s01", "initial-velocities"}) == 16535013694585056412ULL);
  CHECK(gsr::derive_seed(2005, {"rain-like", "s02", "initial-velocities"}) !=
        gsr::derive_seed(2005, {"rain-like", "s01", "initial-velocities"}));
  CHECK(gsr::derive_seed(2006, {"rain-like", "s01"}) != gsr::derive_seed(2005, {"rain-like", "s01"}));
}

TEST_CASE("a stream restored from its state continues the same sequence") {
  RandomStream rng(99);
  for (int i = 0; i < 10; ++i) rng.next_u64();
  RandomStream copy = RandomStream::from_state(rng.state());
  for (int i = 0; i < 100; ++i) REQUIRE(copy.next_u64() == rng.next_u64());
  CHECK_THROWS(RandomStream::from_state(RandomStream::State{}));
}
