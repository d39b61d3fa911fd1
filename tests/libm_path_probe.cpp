// Prints a digest of glibc's libm results (exp, log, pow, sin, cos, atan2) on a fixed set
// of arguments. glibc picks FMA or SSE2 code for these by CPU at run time, and they differ
// in the last bit between the two, so the digest tells which path this process took:
// tests/no_fma.sh compares it with and without GLIBC_TUNABLES to know whether the mask
// changes anything on this CPU.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

int main() {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the result bits
  auto mix = [&](double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    for (int k = 0; k < 8; ++k) h = (h ^ ((b >> (8 * k)) & 0xff)) * 1099511628211ull;
  };
  volatile double scale = 1.0;  // keeps the calls at run time
  for (int i = 1; i <= 20000; ++i) {
    const double x = scale * (0.37 + 0.001234567 * i);
    mix(std::exp(x * 0.1));
    mix(std::log(x));
    mix(std::pow(x, 1.37));
    mix(std::sin(x));
    mix(std::cos(x));
    mix(std::atan2(x, 1.7));
  }
  std::printf("%016llx\n", static_cast<unsigned long long>(h));
  return 0;
}
