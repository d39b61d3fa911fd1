// The value types the contact law is written for: double (one pair) or Pack (two pairs in
// one 128-bit register: SSE2 on x86-64, NEON on aarch64, through the compiler's vector
// extension), with the few operations the law needs given the same semantics on both.
// Packed IEEE operations round exactly as the scalar ones, and sqrt is correctly rounded,
// so a pair gets the same bits either way and on every machine.
#pragma once

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <cmath>
#include <cstdint>

namespace gsr::dem {

using Pack = double __attribute__((vector_size(16)));
using PackBits = decltype(Pack{} < Pack{});  // lane masks: all bits set where true

template <class V> V splat(double v);
template <> inline double splat<double>(double v) { return v; }
template <> inline Pack splat<Pack>(double v) { return Pack{v, v}; }

inline double abs_of(double v) { return std::fabs(v); }
inline Pack abs_of(Pack v) {
  constexpr std::int64_t magnitude = 0x7fffffffffffffff;
  return (Pack)((PackBits)v & PackBits{magnitude, magnitude});
}
// std::min and std::max, written out (for NaN and signed zeros these are their semantics).
template <class V> V min_of(V a, V b) { return b < a ? b : a; }
template <class V> V max_of(V a, V b) { return a < b ? b : a; }

inline double square_root(double v) { return std::sqrt(v); }
#if defined(__SSE2__)
inline Pack square_root(Pack v) { return (Pack)_mm_sqrt_pd((__m128d)v); }
#else
inline Pack square_root(Pack v) { return Pack{std::sqrt(v[0]), std::sqrt(v[1])}; }
#endif

}  // namespace gsr::dem
