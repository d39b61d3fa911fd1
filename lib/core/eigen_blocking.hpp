// Eigen's dense products (which SparseLU reaches on wide supernodes) split their loops into
// blocks sized from the cache sizes Eigen reads off the CPU at run time; another blocking
// sums in another order, so the same binary on the same input gives other last bits on a
// CPU with other caches. pin_eigen_blocking() replaces what Eigen read by fixed sizes, the
// same on every machine, before any product runs.
#pragma once

#include <cstddef>

namespace gsr {

// The pinned sizes: those of the machine that produced golden/paper (AMD Zen 1: L1d 32 KiB,
// L2 512 KiB, L3 8 MiB), with which its contents were computed. They decide only the
// blocking, never the accuracy of a result.
inline constexpr std::ptrdiff_t pinned_l1_cache = 32768;
inline constexpr std::ptrdiff_t pinned_l2_cache = 524288;
inline constexpr std::ptrdiff_t pinned_l3_cache = 8388608;

// Sets Eigen's cache sizes to the pinned ones, once per process (thread-safe; later calls
// do nothing). Called by every stage before its work and by every library entry point
// that uses Eigen's sparse or dynamic-size dense products.
void pin_eigen_blocking();

}  // namespace gsr
