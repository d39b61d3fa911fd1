// The vector width of the integrator's loops: the widest the CPU has, or the one named by
// the environment variable GSR_VECTOR_WIDTH (baseline, avx2 or avx512), which tests and
// benchmarks use to compare the widths on one machine. Every width gives the same bits
// (integrator_loops.inc); only the speed differs.
#pragma once

#include <string>
#include <vector>

namespace gsr::dem {

enum class VectorWidth { baseline, avx2, avx512 };

const char* vector_width_name(VectorWidth w);  // "baseline" (SSE2), "avx2", "avx512"
// The widths this CPU can run, narrowest first (always at least baseline).
std::vector<VectorWidth> supported_vector_widths();
// GSR_VECTOR_WIDTH if set (a name this CPU cannot run, or an unknown one, is a bad-input
// gsr::Error naming the variable), else the widest supported.
VectorWidth chosen_vector_width();

}  // namespace gsr::dem
