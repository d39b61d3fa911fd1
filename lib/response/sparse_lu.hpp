// The sparse LU factorization of the static solve (Eigen's SparseLU, COLAMD ordering)
// behind an interface of plain arrays, in a translation unit of its own. Its supernodes
// reach Eigen's dense kernels, whose SIMD form differs per instruction set (SSE2 on
// x86-64; NEON fuses multiply-adds and blocks by 32 registers), so a vectorised build gives
// other last bits on aarch64. With GSR_PORTABLE_SOLVE (the default), this one unit uses
// Eigen's scalar kernels instead, the same operations in the same order on every machine (docs/
// reproducibility.md); Eigen is then compiled there under another namespace, so that its
// scalar templates never meet the vectorised ones of the other units (one definition each).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"

namespace gsr::response {

// The factorization found the matrix singular: a grain or a group of grains that the
// network does not hold. An internal error, of its own type so that a caller that can
// try another network (the frictional periodic cell) tells it from every other failure.
class SingularNetwork : public Error {
 public:
  explicit SingularNetwork(std::string message) : Error(ErrorKind::internal, std::move(message)) {}
};

class SparseLu {
 public:
  // Factorizes the n x n matrix stored by columns (Eigen's compressed storage): column c
  // holds rows[starts[c] .. starts[c + 1]) with those values. A singular matrix throws
  // SingularNetwork with SparseLU's message.
  SparseLu(std::int64_t n, const int* starts, const int* rows, const double* values);
  ~SparseLu();
  SparseLu(const SparseLu&) = delete;
  SparseLu& operator=(const SparseLu&) = delete;

  // rhs := A^-1 rhs.
  void solve(std::vector<double>& rhs) const;

  // For the tests that emulate other machines (tests/response/emulate_machine.cpp): sets the
  // cache sizes from which this unit's Eigen sizes the blocks of its dense kernels. With
  // after_pin false, as a CPU with those caches would report them: the pin before the first
  // factorization replaces them. With after_pin true they replace the pin, to show that the
  // sizes would change bits.
  static void set_cache_sizes_for_test(std::ptrdiff_t l1, std::ptrdiff_t l2, std::ptrdiff_t l3, bool after_pin);

  // "vectorised" or "scalar (portable)": how this build's kernels are compiled.
  static const char* kernels();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gsr::response
