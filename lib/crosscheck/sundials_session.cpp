// SUNDIALS plumbing shared by the CVODE drivers (sundials_session.hpp).
#include "crosscheck/sundials_session.hpp"

#include <cvode/cvode.h>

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

}  // namespace gsr::crosscheck
