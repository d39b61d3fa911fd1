// SUNDIALS plumbing shared by the CVODE drivers (two_disc_cvode.cpp, packing_cvode.cpp):
// ownership of the SUNDIALS objects of a run, and CVODE failures turned into gsr::Error.
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

#include <string>

namespace gsr::crosscheck {

// Owns the SUNDIALS objects of one CVODE run (freed in reverse order of creation); a
// driver creates the ones it needs, the others stay null.
struct SundialsSession {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  N_Vector atol = nullptr;  // per-component absolute tolerances, if the driver uses them
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  void* cvode = nullptr;
  SundialsSession() = default;
  SundialsSession(const SundialsSession&) = delete;
  SundialsSession& operator=(const SundialsSession&) = delete;
  ~SundialsSession();
};

// Throws gsr::Error::internal if `flag`, returned by the SUNDIALS function `call`, is a
// failure (< 0). `callback_failure` is the message a callback recorded before returning
// -1 (empty if none): CVODE only reports that the callback failed, not why.
void check_cvode(int flag, const char* call, const std::string& callback_failure);

// Throws gsr::Error::internal if a SUNDIALS constructor returned null.
void require_created(const void* object, const char* what);

}  // namespace gsr::crosscheck
