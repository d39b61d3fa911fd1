// SUNDIALS plumbing shared by the CVODE drivers (two_disc_cvode.cpp, packing_cvode.cpp):
// ownership of the SUNDIALS objects of a run, and CVODE failures turned into gsr::Error.
#pragma once

#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

#include <exception>
#include <string>
#include <vector>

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

// A CVODE callback's body run so that nothing is thrown through C: 0 when `body` returns,
// -1 (unrecoverable) when it throws, its message kept in `failure` for check_cvode.
template <class Body>
int guarded_callback(std::string& failure, Body&& body) {
  try {
    body();
    return 0;
  } catch (const std::exception& e) {
    failure = e.what();
    return -1;
  }
}

// Throws gsr::Error::internal if a SUNDIALS constructor returned null.
void require_created(const void* object, const char* what);

// The work counters CVODE keeps since its last (re)initialisation, read with check_cvode.
struct CvodeWork {
  long steps = 0, rhs = 0, rhs_jacobian = 0, jacobians = 0, root_evals = 0;
};
CvodeWork cvode_work(void* cvode, const std::string& callback_failure);

// Adds w to a driver's own counters (any struct with the five fields of CvodeWork).
template <class Counts>
void add_work(Counts& c, const CvodeWork& w) {
  c.steps += w.steps;
  c.rhs += w.rhs;
  c.rhs_jacobian += w.rhs_jacobian;
  c.jacobians += w.jacobians;
  c.root_evals += w.root_evals;
}

// The settings every driver shares, refused as bad input (exit 2 in a stage): rtol > 0
// and finite, max_steps > 0, output times finite, >= 0 and non-decreasing.
void validate_run(const std::vector<double>& times, double rtol, long max_steps);

}  // namespace gsr::crosscheck
