// CVODE driver of the two-disc model (SUNDIALS 6.4 API).
//
// One CVODE memory for the whole run: BDF with the default Newton iteration, dense matrix
// and dense direct solver, scalar tolerances, four event functions (TwoDiscModel::events)
// with per-regime directions. At a root CVODE returns the state just past the zero; the
// model picks the next regime (and the spring of a new stick phase), and CVodeReInit
// restarts the integration there at order 1: the discarded history spans the
// discontinuity, so keeping it would cost accuracy. CVodeReInit zeroes the counters, so
// they are added up before each restart.
#include "crosscheck/two_disc_cvode.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <exception>
#include <string>

#include "core/error.hpp"
#include "crosscheck/sundials_session.hpp"

namespace gsr::crosscheck {

namespace {

// What the C callbacks see. Exceptions must not cross CVODE's C frames: a callback that
// throws records the message and returns -1 (unrecoverable), the driver rethrows.
struct Problem {
  const TwoDiscModel* model = nullptr;
  Mode mode;
  std::string failure;
};

int rhs_callback(sunrealtype, N_Vector y, N_Vector ydot, void* user) {
  auto* p = static_cast<Problem*>(user);
  return guarded_callback(p->failure, [&] { p->model->rhs(p->mode, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)); });
}

int root_callback(sunrealtype, N_Vector y, sunrealtype* g, void* user) {
  auto* p = static_cast<Problem*>(user);
  return guarded_callback(p->failure, [&] { p->model->events(p->mode, N_VGetArrayPointer(y), g); });
}

void add_counts(void* cvode, CvodeCounts& c, const Problem& p) {
  add_work(c, cvode_work(cvode, p.failure));
}

void set_directions(void* cvode, const TwoDiscModel& model, const Problem& p) {
  std::array<int, TwoDiscModel::kEvents> dir = model.event_directions(p.mode);
  check_cvode(CVodeSetRootDirection(cvode, dir.data()), "CVodeSetRootDirection", p.failure);
}

void validate(const std::vector<double>& times, const CvodeSettings& s) {
  validate_run(times, s.rtol, s.max_steps);
  if (!(s.atol >= 0.0) || !std::isfinite(s.atol))
    throw Error::input("invalid CVODE absolute tolerance", {"", "atol", std::to_string(s.atol), ">= 0"});
}

}  // namespace

TrajectorySample sample_of(const TwoDiscModel& model, Mode mode, double t, const double* y) {
  TrajectorySample s;
  s.t = t;
  for (std::size_t d = 0; d < 2; ++d) s.disc[d] = model.disc_state(y, d);
  s.regime = mode.regime;
  s.xi = model.spring(mode, y);
  model.contact_force(mode, y, s.f_n, s.f_t);
  s.delta = model.kinematics(y).delta;
  return s;
}

CvodeTrajectory integrate_cvode(const TwoDiscSetup& setup, const std::vector<double>& times,
                                const CvodeSettings& settings) {
  validate(times, settings);
  const TwoDiscModel model(setup);
  Problem problem;
  problem.model = &model;

  SundialsSession sun;
  check_cvode(SUNContext_Create(nullptr, &sun.context), "SUNContext_Create", problem.failure);
  sun.y = N_VNew_Serial(static_cast<sunindextype>(kStateSize), sun.context);
  require_created(sun.y, "N_Vector");
  double* y = N_VGetArrayPointer(sun.y);
  const std::array<double, kStateSize> y0 = model.initial_state();
  for (std::size_t k = 0; k < kStateSize; ++k) y[k] = y0[k];
  problem.mode = model.initial_mode(y);

  sun.cvode = CVodeCreate(CV_BDF, sun.context);
  require_created(sun.cvode, "CVODE memory");
  void* cv = sun.cvode;
  check_cvode(CVodeInit(cv, rhs_callback, 0.0, sun.y), "CVodeInit", problem.failure);
  check_cvode(CVodeSStolerances(cv, settings.rtol, settings.atol), "CVodeSStolerances", problem.failure);
  check_cvode(CVodeSetUserData(cv, &problem), "CVodeSetUserData", problem.failure);
  check_cvode(CVodeSetMaxNumSteps(cv, settings.max_steps), "CVodeSetMaxNumSteps", problem.failure);
  const auto n = static_cast<sunindextype>(kStateSize);
  sun.matrix = SUNDenseMatrix(n, n, sun.context);
  require_created(sun.matrix, "dense matrix");
  sun.solver = SUNLinSol_Dense(sun.y, sun.matrix, sun.context);
  require_created(sun.solver, "dense linear solver");
  // With a linear solver attached CVODE uses its Newton iteration; no Jacobian routine:
  // difference quotients (their RHS calls are counted apart).
  check_cvode(CVodeSetLinearSolver(cv, sun.solver, sun.matrix), "CVodeSetLinearSolver", problem.failure);
  check_cvode(CVodeRootInit(cv, TwoDiscModel::kEvents, root_callback), "CVodeRootInit", problem.failure);
  set_directions(cv, model, problem);

  CvodeTrajectory out;
  out.samples.reserve(times.size());
  double t = 0.0;
  // The linear solver's counters are zeroed at the first CVode call after a restart, not
  // by CVodeReInit: a restart with no call after it has nothing left to add.
  bool restarted = false;
  for (double tout : times) {
    while (t < tout) {
      sunrealtype tret = t;
      const int flag = CVode(cv, tout, sun.y, &tret, CV_NORMAL);
      check_cvode(flag, "CVode", problem.failure);
      restarted = false;
      if (flag != CV_ROOT_RETURN) {
        t = tout;
        break;
      }
      int fired[TwoDiscModel::kEvents] = {0, 0, 0, 0};
      check_cvode(CVodeGetRootInfo(cv, fired), "CVodeGetRootInfo", problem.failure);
      const Mode next = model.transition(problem.mode, fired, y);
      out.changes.push_back({tret, problem.mode.regime, next.regime});
      if (out.changes.size() > settings.max_events)
        throw Error::internal("two-disc CVODE run: too many regime changes (chattering?)",
                              {"", "max_events", std::to_string(settings.max_events), ""});
      add_counts(cv, out.counts, problem);
      problem.mode = next;
      t = tret;
      check_cvode(CVodeReInit(cv, t, sun.y), "CVodeReInit", problem.failure);
      set_directions(cv, model, problem);
      ++out.counts.restarts;
      restarted = true;
    }
    out.samples.push_back(sample_of(model, problem.mode, tout, y));
  }
  if (!restarted) add_counts(cv, out.counts, problem);
  return out;
}

}  // namespace gsr::crosscheck
