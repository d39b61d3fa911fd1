// The static solve as another machine would run it: Eigen sizes the blocks of its dense
// products from the cache sizes it reads off the CPU, so this program first sets the cache
// sizes it is given (what Eigen would have read on a CPU with those caches), then solves
// K u = f for several point loads on a network large enough for SparseLU to reach the
// blocked product kernels, and prints the SHA-256 of the bits of every displacement.
// tests/response/emulate_machine.sh runs it under several cache sizes, glibc hwcaps masks,
// thread counts and qemu CPU models, and requires one digest.
//
//   emulate_machine THREADS [L1 L2 L3 [--unpinned]]
//
// --unpinned sets the cache sizes once more after the network is built, i.e. after the
// library has pinned them: the solve then runs with the emulated sizes, which shows that
// the network does reach code whose bits depend on them.
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "core/sha256.hpp"
#include "dem/engine.hpp"
#include "helpers.hpp"
#include "response/sparse_lu.hpp"
#include "response/static_network.hpp"

using namespace gsr;

namespace {

// A compressed triangular lattice (pitch 0.99, radii 0.495 .. 0.5: every neighbour
// overlaps by up to 1 % of a diameter) of `columns` x `rows` discs on a fixed bottom row, periodic in x:
// six contacts per disc, so the factors have wide supernodes.
dem::Packing lattice(int columns, int rows) {
  const double a = 0.99;  // lattice pitch (diameter 1)
  dem::Packing p;
  p.width = a * columns;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      const double radius = 0.5 - 0.005 * std::fmod(0.618034 * (r * columns + c), 1.0);
      const double x = a * (c + 0.5 * (r % 2));
      const double y = 0.5 + a * std::sqrt(3.0) / 2.0 * r;
      p.add(radius, x, y, r == 0);
    }
  return p;
}

std::string bits_digest(const std::vector<std::vector<double>>& fields) {
  std::string bytes;
  for (const auto& f : fields) bytes.append(reinterpret_cast<const char*>(f.data()), f.size() * sizeof(double));
  return sha256_hex(bytes);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 5 && argc != 6) {
    std::fprintf(stderr, "usage: emulate_machine THREADS [L1 L2 L3 [--unpinned]]\n");
    return 2;
  }
  const int threads = std::max(1, std::atoi(argv[1]));
  const bool emulate_caches = argc >= 5;
  const std::ptrdiff_t l1 = emulate_caches ? std::atol(argv[2]) : 0, l2 = emulate_caches ? std::atol(argv[3]) : 0,
                       l3 = emulate_caches ? std::atol(argv[4]) : 0;
  const bool unpinned = argc == 6 && std::string(argv[5]) == "--unpinned";
  // The CPU this run pretends to be, for the program's Eigen and for the sparse LU's own
  // (sparse_lu.hpp: the same one in a vectorised build).
  if (emulate_caches) {
    Eigen::setCpuCacheSizes(l1, l2, l3);
    response::SparseLu::set_cache_sizes_for_test(l1, l2, l3, false);
  }

  const dem::Packing p = lattice(48, 48);
  const dem::EngineParams params = dem::test::paper_params(p, 1.0, 0.5);
  const dem::Engine engine(p, params);
  const response::StaticNetwork net(engine.snapshot(), params);
  if (unpinned) {
    Eigen::setCpuCacheSizes(l1, l2, l3);
    response::SparseLu::set_cache_sizes_for_test(l1, l2, l3, true);
  }
  const response::StaticState s = net.state();

  // One vertical and one oblique point load on each of two top grains, shared among the threads.
  const std::size_t n = p.size();
  constexpr int loads = 4;
  std::vector<std::vector<double>> out(3 * loads);
  auto solve = [&](int k) {
    std::vector<double> fx(n, 0.0), fy(n, 0.0);
    const std::size_t top = n - 1 - static_cast<std::size_t>(7 * (k / 2));
    fy[top] = -1.0;
    if (k % 2) fx[top] = 1.0;
    net.linear_response(s, fx, fy, out[3 * k], out[3 * k + 1], out[3 * k + 2]);
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (int k = t; k < loads; k += threads) solve(k);
    });
  for (std::thread& t : pool) t.join();
  std::printf("%s\n", bits_digest(out).c_str());
  return 0;
}
