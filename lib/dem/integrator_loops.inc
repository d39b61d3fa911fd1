// The integrators' loops (integrator.cpp), included once per vector width: compiled for
// the SSE2 baseline, for AVX2 and for AVX-512 in turn, each copy in its own namespace.
// No include guard on purpose.
//
// These loops have no branch on the fixed flag, so that the compiler can vectorise
// them (element-wise IEEE operations: same bits). Fixed discs stay put because their
// q1 = q2 = q3 = 0 (the predictor adds exact zeros) and their correction is multiplied by
// mobile[i] = 0. The loops are free functions of plain restrict pointers: GCC vectorises
// them; as member code it did not.
//
// They are element-wise IEEE additions and multiplications in a fixed order, with no FMA
// (-ffp-contract=off, and no width enables FMA): every width gives the same bits.

// The schemes on one element, shared by the separate loops and the joined ones (so that
// correct_predict does exactly what correct followed by predict does).
inline double gear_misfit(double f, double im, double mobile, double q2, double half_h2,
                          double a_const) {
  return mobile * (half_h2 * (f * im + a_const) - q2);
}
inline void gear_correct(double& q0, double& q1, double& q2, double& q3, double d) {
  q0 += kC0 * d;
  q1 += kC1 * d;
  q2 += d;  // c2 = 1
  q3 += kC3 * d;
}
inline void gear_predict(double& q0, double& q1, double& q2, double q3) {
  const double a = q1, b = q2;
  q0 += a + b + q3;
  q1 = a + 2.0 * b + 3.0 * q3;
  q2 = b + 3.0 * q3;
}
inline double verlet_q2(double f, double im, double mobile, double half_h2, double a_const) {
  return mobile * (half_h2 * (f * im + a_const));
}

void predict_gear(double* __restrict q0, double* __restrict q1, double* __restrict q2,
                  const double* __restrict q3, double* __restrict v, double inv_h,
                  std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    double x = q0[i], a = q1[i], b = q2[i];
    gear_predict(x, a, b, q3[i]);
    q0[i] = x;
    q1[i] = a;
    q2[i] = b;
    v[i] = a * inv_h;
  }
}

void predict_verlet(double* __restrict q0, const double* __restrict q1,
                    const double* __restrict q2, double* __restrict v, double k, double inv_h,
                    std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    q0[i] += q1[i] + q2[i];
    v[i] = (q1[i] + k * q2[i]) * inv_h;
  }
}

void correct_gear(double* __restrict q0, double* __restrict q1, double* __restrict q2,
                  double* __restrict q3, const double* __restrict f, const double* __restrict im,
                  const double* __restrict mobile, double half_h2, double a_const, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const double d = gear_misfit(f[i], im[i], mobile[i], q2[i], half_h2, a_const);
    double x = q0[i], a = q1[i], b = q2[i], e = q3[i];
    gear_correct(x, a, b, e, d);
    q0[i] = x;
    q1[i] = a;
    q2[i] = b;
    q3[i] = e;
  }
}

void correct_verlet(double* __restrict q1, double* __restrict q2, const double* __restrict f,
                    const double* __restrict im, const double* __restrict mobile, double half_h2,
                    double a_const, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const double q2_new = verlet_q2(f[i], im[i], mobile[i], half_h2, a_const);
    q1[i] += q2[i] + q2_new;
    q2[i] = q2_new;
  }
}

// Gear: the misfit, corrector and predictor of each element in one pass over memory.
void correct_predict_gear(double* __restrict q0, double* __restrict q1, double* __restrict q2,
                          double* __restrict q3, double* __restrict v, const double* __restrict f,
                          const double* __restrict im, const double* __restrict mobile, double half_h2,
                          double a_const, double inv_h, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    double x = q0[i], a = q1[i], b = q2[i], e = q3[i];
    gear_correct(x, a, b, e, gear_misfit(f[i], im[i], mobile[i], b, half_h2, a_const));
    gear_predict(x, a, b, e);
    q0[i] = x;
    q1[i] = a;
    q2[i] = b;
    q3[i] = e;
    v[i] = a * inv_h;
  }
}

void correct_predict_verlet(double* __restrict q0, double* __restrict q1, double* __restrict q2,
                            double* __restrict v, const double* __restrict f,
                            const double* __restrict im, const double* __restrict mobile,
                            double half_h2, double a_const, double k, double inv_h,
                            std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const double q2_new = verlet_q2(f[i], im[i], mobile[i], half_h2, a_const);
    const double q1_new = q1[i] + (q2[i] + q2_new);
    q0[i] += q1_new + q2_new;
    q1[i] = q1_new;
    q2[i] = q2_new;
    v[i] = (q1_new + k * q2_new) * inv_h;
  }
}

