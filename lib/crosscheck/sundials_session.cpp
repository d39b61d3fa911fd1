// SUNDIALS plumbing shared by the CVODE drivers (sundials_session.hpp).
#include "crosscheck/sundials_session.hpp"

#include <cvode/cvode.h>

#include <cmath>
#include <cstdlib>

#include "core/error.hpp"

namespace gsr::crosscheck {

namespace {

std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);  // malloc'ed by SUNDIALS
  std::string s = name ? name : std::to_string(flag);
  std::free(name);
  return s;
}

}  // namespace

SundialsSession::~SundialsSession() {
  if (cvode) CVodeFree(&cvode);
  if (solver) SUNLinSolFree(solver);
  if (matrix) SUNMatDestroy(matrix);
  if (atol) N_VDestroy(atol);
  if (y) N_VDestroy(y);
  if (context) SUNContext_Free(&context);
}

void check_cvode(int flag, const char* call, const std::string& callback_failure) {
  if (flag >= 0) return;
  std::string what = std::string("CVODE failed in ") + call;
  if (!callback_failure.empty()) what += ": " + callback_failure;
  throw Error::internal(what, {"", call, flag_name(flag), "CV_SUCCESS"});
}

void require_created(const void* object, const char* what) {
  if (!object) throw Error::internal(std::string("SUNDIALS could not create ") + what, {"", what, "", ""});
}

CvodeWork cvode_work(void* cvode, const std::string& callback_failure) {
  CvodeWork w;
  check_cvode(CVodeGetNumSteps(cvode, &w.steps), "CVodeGetNumSteps", callback_failure);
  check_cvode(CVodeGetNumRhsEvals(cvode, &w.rhs), "CVodeGetNumRhsEvals", callback_failure);
  check_cvode(CVodeGetNumLinRhsEvals(cvode, &w.rhs_jacobian), "CVodeGetNumLinRhsEvals", callback_failure);
  check_cvode(CVodeGetNumJacEvals(cvode, &w.jacobians), "CVodeGetNumJacEvals", callback_failure);
  check_cvode(CVodeGetNumGEvals(cvode, &w.root_evals), "CVodeGetNumGEvals", callback_failure);
  return w;
}

void validate_run(const std::vector<double>& times, double rtol, long max_steps) {
  if (!(rtol > 0.0) || !std::isfinite(rtol))
    throw Error::input("invalid CVODE relative tolerance", {"", "rtol", std::to_string(rtol), "> 0"});
  if (max_steps <= 0)
    throw Error::input("invalid CVODE step limit", {"", "max_steps", std::to_string(max_steps), "> 0"});
  double last = 0.0;
  for (double t : times) {
    if (!std::isfinite(t) || t < last)
      throw Error::input("output times must be finite, >= 0 and non-decreasing",
                         {"", "times", std::to_string(t), ">= " + std::to_string(last)});
    last = t;
  }
}

}  // namespace gsr::crosscheck
