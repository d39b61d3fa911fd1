#include "dem/vector_width.hpp"

#include <cstdlib>

#include "core/error.hpp"

namespace gsr::dem {

const char* vector_width_name(VectorWidth w) {
  switch (w) {
    case VectorWidth::avx2: return "avx2";
    case VectorWidth::avx512: return "avx512";
    case VectorWidth::baseline: break;
  }
  return "baseline";
}

std::vector<VectorWidth> supported_vector_widths() {
  std::vector<VectorWidth> widths{VectorWidth::baseline};
#if defined(__x86_64__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2")) widths.push_back(VectorWidth::avx2);
  if (__builtin_cpu_supports("avx512f")) widths.push_back(VectorWidth::avx512);
#endif  // elsewhere (aarch64: NEON) the baseline is the one width
  return widths;
}

VectorWidth chosen_vector_width() {
  const std::vector<VectorWidth> widths = supported_vector_widths();
  const char* env = std::getenv("GSR_VECTOR_WIDTH");
  if (env == nullptr || *env == '\0') return widths.back();
  std::string allowed;
  for (VectorWidth w : widths) {
    if (vector_width_name(w) == std::string(env)) return w;
    allowed += (allowed.empty() ? "" : ", ") + std::string(vector_width_name(w));
  }
  throw Error::input("vector width unknown or not supported by this CPU",
                     {.key = "GSR_VECTOR_WIDTH", .value = env, .expected = allowed});
}

}  // namespace gsr::dem
