// Transcendental functions whose bits do not depend on the CPU. glibc's libm picks FMA
// or non-FMA code paths at run time and the results differ in the last bit; SLEEF's
// portable scalar versions (1.0-ulp accuracy) give the same bits everywhere. Use these,
// never <cmath>'s, for any value that reaches an artifact. (sqrt is exact in IEEE 754
// and may come from <cmath>.)
#pragma once

#include <sleef.h>

namespace gsr::det {

inline double sin(double x) { return Sleef_sind1_u10purec(x); }
inline double cos(double x) { return Sleef_cosd1_u10purec(x); }
inline double exp(double x) { return Sleef_expd1_u10purec(x); }
inline double log(double x) { return Sleef_logd1_u10purec(x); }
inline double atan2(double y, double x) { return Sleef_atan2d1_u10purec(y, x); }

inline constexpr double pi = 3.141592653589793238462643383279502884;

}  // namespace gsr::det
