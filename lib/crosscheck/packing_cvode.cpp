// CVODE driver of the packing overload (SUNDIALS 6.4 API).
//
// One CVODE memory for the run: BDF with Newton iteration, vector absolute tolerances
// (rtol x natural scale of each component), one event function per regime boundary of
// every contact and candidate pair (PackingModel::events), all watched falling through 0.
// The ramp's end is a stop time followed by CVodeReInit: F(t) has a kink there, and a BDF
// history spanning it would cost accuracy. CVodeReInit zeroes the integrator's counters
// and the linear solver's at the next CVode call, so they are summed before each restart.
//
// Sparse Jacobian: the RHS of disc k depends on the discs it touches and on the springs
// of its contacts only. Discs at graph distance >= 3 (no common neighbour) have disjoint
// rows, so one component of all of them is perturbed in one RHS call; likewise the
// springs of contacts sharing no mobile disc. The angles enter no RHS row (contact points
// do not depend on them): their columns are exact zeros, no call needed.
#include "crosscheck/packing_cvode.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <exception>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "crosscheck/sundials_session.hpp"

namespace gsr::crosscheck {

namespace {

// Column groups of the sparse Jacobian and its fixed CSC pattern.
struct SparsePattern {
  std::vector<std::vector<std::size_t>> rows;    // per column, ascending
  std::vector<std::vector<std::size_t>> groups;  // columns perturbed together
  std::vector<std::size_t> zero_columns;         // angle columns: exact zeros
  std::size_t nonzeros = 0;
};

SparsePattern sparse_pattern(const PackingModel& m) {
  const std::size_t mobile = m.mobile().size(), contacts = m.contacts().size();
  const auto& nbr = m.mobile_neighbours();
  const auto& disc_contacts = m.mobile_contacts();
  SparsePattern p;
  p.rows.resize(m.state_size());
  std::vector<std::vector<std::size_t>> closed(mobile);  // {k} and its neighbours
  for (std::size_t k = 0; k < mobile; ++k) {
    closed[k].push_back(k);
    closed[k].insert(closed[k].end(), nbr[k].begin(), nbr[k].end());
    std::sort(closed[k].begin(), closed[k].end());
    closed[k].erase(std::unique(closed[k].begin(), closed[k].end()), closed[k].end());
    std::vector<std::size_t> rows = {6 * k, 6 * k + 1, 6 * k + 2};
    for (std::size_t l : closed[k])
      for (std::size_t r = 3; r < 6; ++r) rows.push_back(6 * l + r);
    for (std::uint32_t c : disc_contacts[k]) rows.push_back(m.xi_index(c));
    std::sort(rows.begin(), rows.end());
    for (std::size_t comp = 0; comp < 6; ++comp) p.rows[6 * k + comp] = rows;
  }
  for (std::size_t c = 0; c < contacts; ++c) {
    std::vector<std::size_t> rows = {m.xi_index(c)};  // the diagonal, for I - gamma J
    for (std::uint32_t d : {m.contacts()[c].i, m.contacts()[c].j})
      if (m.mobile_slot(d) >= 0)
        for (std::size_t r = 3; r < 6; ++r) rows.push_back(6 * std::size_t(m.mobile_slot(d)) + r);
    std::sort(rows.begin(), rows.end());
    p.rows[m.xi_index(c)] = rows;
  }
  for (const auto& r : p.rows) p.nonzeros += r.size();

  // Greedy distance-2 colouring of the discs, in slot order (deterministic).
  std::vector<int> colour(mobile, -1);
  int colours = 0;
  for (std::size_t k = 0; k < mobile; ++k) {
    std::vector<char> used(static_cast<std::size_t>(colours) + 1, 0);
    for (std::size_t l : closed[k])
      for (std::size_t q : closed[l])
        if (colour[q] >= 0) used[static_cast<std::size_t>(colour[q])] = 1;
    int c = 0;
    while (used[static_cast<std::size_t>(c)]) ++c;
    colour[k] = c;
    colours = std::max(colours, c + 1);
  }
  for (int c = 0; c < colours; ++c)
    for (std::size_t comp : {0, 1, 3, 4, 5}) {
      std::vector<std::size_t> g;
      for (std::size_t k = 0; k < mobile; ++k)
        if (colour[k] == c) g.push_back(6 * k + comp);
      p.groups.push_back(std::move(g));
    }
  for (std::size_t k = 0; k < mobile; ++k) p.zero_columns.push_back(6 * k + 2);

  // Springs: contacts sharing no mobile disc go together (greedy edge colouring).
  std::vector<std::vector<int>> disc_colours(mobile);  // colours taken at each disc
  std::vector<std::vector<std::size_t>> spring_groups;
  for (std::size_t c = 0; c < contacts; ++c) {
    std::vector<std::size_t> ends;
    for (std::uint32_t d : {m.contacts()[c].i, m.contacts()[c].j})
      if (m.mobile_slot(d) >= 0) ends.push_back(std::size_t(m.mobile_slot(d)));
    int g = 0;
    auto taken = [&](int col) {
      for (std::size_t e : ends)
        if (std::find(disc_colours[e].begin(), disc_colours[e].end(), col) != disc_colours[e].end()) return true;
      return false;
    };
    while (taken(g)) ++g;
    for (std::size_t e : ends) disc_colours[e].push_back(g);
    if (spring_groups.size() <= std::size_t(g)) spring_groups.resize(std::size_t(g) + 1);
    spring_groups[std::size_t(g)].push_back(m.xi_index(c));
  }
  for (auto& g : spring_groups) p.groups.push_back(std::move(g));
  return p;
}

// What the C callbacks see. Exceptions must not cross CVODE's C frames: a callback that
// throws records the message and returns -1 (unrecoverable), the driver rethrows.
struct Problem {
  const PackingModel* model = nullptr;
  const SparsePattern* pattern = nullptr;
  std::vector<double> scales;
  std::vector<double> y_work, f_work;
  long jacobian_rhs = 0;
  std::string failure;
};

int rhs_callback(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* p = static_cast<Problem*>(user);
  return guarded_callback(p->failure, [&] { p->model->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)); });
}

int root_callback(sunrealtype, N_Vector y, sunrealtype* g, void* user) {
  auto* p = static_cast<Problem*>(user);
  return guarded_callback(p->failure, [&] { p->model->events(N_VGetArrayPointer(y), g); });
}

// Grouped forward differences into the CSC matrix (the whole pattern is rewritten each
// time: CVODE forms I - gamma J in the same storage).
int sparse_jacobian(sunrealtype t, N_Vector yv, N_Vector fy, SUNMatrix jac, void* user, N_Vector, N_Vector,
                    N_Vector) {
  auto* p = static_cast<Problem*>(user);
  try {
    const SparsePattern& pat = *p->pattern;
    const double* y = N_VGetArrayPointer(yv);
    const double* f0 = N_VGetArrayPointer(fy);
    const std::size_t n = pat.rows.size();
    sunindextype* colptr = SUNSparseMatrix_IndexPointers(jac);
    sunindextype* rowval = SUNSparseMatrix_IndexValues(jac);
    double* data = SUNSparseMatrix_Data(jac);
    std::vector<std::size_t> start(n + 1, 0);
    for (std::size_t j = 0; j < n; ++j) start[j + 1] = start[j] + pat.rows[j].size();
    for (std::size_t j = 0; j <= n; ++j) colptr[j] = static_cast<sunindextype>(start[j]);
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t k = 0; k < pat.rows[j].size(); ++k) {
        rowval[start[j] + k] = static_cast<sunindextype>(pat.rows[j][k]);
        data[start[j] + k] = 0.0;
      }
    const double root_eps = std::sqrt(std::numeric_limits<double>::epsilon());
    p->y_work.assign(y, y + n);
    p->f_work.resize(n);
    std::vector<double> inc;
    for (const auto& group : pat.groups) {
      inc.resize(group.size());
      for (std::size_t k = 0; k < group.size(); ++k) {
        const std::size_t j = group[k];
        const double h = root_eps * std::max(std::fabs(y[j]), p->scales[j]);
        p->y_work[j] = y[j] + h;
        inc[k] = p->y_work[j] - y[j];  // the step actually taken
      }
      p->model->rhs(t, p->y_work.data(), p->f_work.data());
      ++p->jacobian_rhs;
      for (std::size_t k = 0; k < group.size(); ++k) {
        const std::size_t j = group[k];
        for (std::size_t r = 0; r < pat.rows[j].size(); ++r) {
          const std::size_t row = pat.rows[j][r];
          data[start[j] + r] = (p->f_work[row] - f0[row]) / inc[k];
        }
        p->y_work[j] = y[j];
      }
    }
    return 0;
  } catch (const std::exception& e) {
    p->failure = e.what();
    return -1;
  }
}

void add_counts(void* cvode, PackingCvodeCounts& c, const Problem& p) {
  long etf = 0, ncf = 0;
  check_cvode(CVodeGetNumErrTestFails(cvode, &etf), "CVodeGetNumErrTestFails", p.failure);
  check_cvode(CVodeGetNumNonlinSolvConvFails(cvode, &ncf), "CVodeGetNumNonlinSolvConvFails", p.failure);
  c.error_test_failures += etf;
  c.newton_failures += ncf;
  add_work(c, cvode_work(cvode, p.failure));
}

void validate(const std::vector<double>& times, const PackingCvodeSettings& s) {
  validate_run(times, s.rtol, s.max_steps);
  if (!(s.atol_factor > 0.0) || !std::isfinite(s.atol_factor))
    throw Error::input("invalid CVODE absolute tolerance factor", {"", "atol_factor", std::to_string(s.atol_factor), "> 0"});
}

}  // namespace

PackingCvodeRun integrate_packing(const PackingModel& model, const std::vector<double>& times,
                                  const PackingCvodeSettings& settings) {
  validate(times, settings);
  const std::clock_t cpu_start = std::clock();
  PackingCvodeRun out;
  Problem problem;
  problem.model = &model;
  problem.scales = model.component_scales();
  const std::size_t n = model.state_size();

  SundialsSession sun;
  check_cvode(SUNContext_Create(nullptr, &sun.context), "SUNContext_Create", problem.failure);
  sun.y = N_VNew_Serial(static_cast<sunindextype>(n), sun.context);
  require_created(sun.y, "N_Vector");
  sun.atol = N_VClone(sun.y);
  require_created(sun.atol, "N_Vector");
  double* y = N_VGetArrayPointer(sun.y);
  const std::vector<double> y0 = model.initial_state();
  std::copy(y0.begin(), y0.end(), y);
  double* atol = N_VGetArrayPointer(sun.atol);
  for (std::size_t k = 0; k < n; ++k) atol[k] = settings.rtol * settings.atol_factor * problem.scales[k];

  sun.cvode = CVodeCreate(CV_BDF, sun.context);
  require_created(sun.cvode, "CVODE memory");
  void* cv = sun.cvode;
  check_cvode(CVodeInit(cv, rhs_callback, 0.0, sun.y), "CVodeInit", problem.failure);
  check_cvode(CVodeSVtolerances(cv, settings.rtol, sun.atol), "CVodeSVtolerances", problem.failure);
  check_cvode(CVodeSetUserData(cv, &problem), "CVodeSetUserData", problem.failure);
  check_cvode(CVodeSetMaxNumSteps(cv, settings.max_steps), "CVodeSetMaxNumSteps", problem.failure);
  check_cvode(CVodeSetStabLimDet(cv, settings.stability_limit_detection ? SUNTRUE : SUNFALSE), "CVodeSetStabLimDet",
              problem.failure);
  check_cvode(CVodeSetMaxOrd(cv, settings.max_order), "CVodeSetMaxOrd", problem.failure);
  const auto nn = static_cast<sunindextype>(n);
  SparsePattern pattern;
  if (settings.solver == PackingLinearSolver::dense) {
    sun.matrix = SUNDenseMatrix(nn, nn, sun.context);
    require_created(sun.matrix, "dense matrix");
    sun.solver = SUNLinSol_Dense(sun.y, sun.matrix, sun.context);
    require_created(sun.solver, "dense linear solver");
    // No Jacobian routine: CVODE's own difference quotients (counted as linear-solver RHS).
    check_cvode(CVodeSetLinearSolver(cv, sun.solver, sun.matrix), "CVodeSetLinearSolver", problem.failure);
  } else {
    pattern = sparse_pattern(model);
    problem.pattern = &pattern;
    sun.matrix = SUNSparseMatrix(nn, nn, static_cast<sunindextype>(pattern.nonzeros), CSC_MAT, sun.context);
    require_created(sun.matrix, "sparse matrix");
    sun.solver = SUNLinSol_KLU(sun.y, sun.matrix, sun.context);
    require_created(sun.solver, "KLU linear solver");
    check_cvode(CVodeSetLinearSolver(cv, sun.solver, sun.matrix), "CVodeSetLinearSolver", problem.failure);
    check_cvode(CVodeSetJacFn(cv, sparse_jacobian), "CVodeSetJacFn", problem.failure);
  }
  const int n_events = static_cast<int>(model.event_count());
  if (n_events > 0) {
    check_cvode(CVodeRootInit(cv, n_events, root_callback), "CVodeRootInit", problem.failure);
    // Every event function is > 0 inside the regime: only falling zeros end it.
    std::vector<int> directions(model.event_count(), -1);
    check_cvode(CVodeSetRootDirection(cv, directions.data()), "CVodeSetRootDirection", problem.failure);
  }

  const double t_end = times.empty() ? 0.0 : times.back();
  const double ramp = model.load().ramp_time;
  bool ramp_done = !(ramp < t_end);
  check_cvode(CVodeSetStopTime(cv, ramp_done ? t_end : ramp), "CVodeSetStopTime", problem.failure);
  out.samples.reserve(times.size());
  double t = 0.0;
  bool called_since_restart = false;
  for (double tout : times) {
    while (t < tout) {
      sunrealtype tret = t;
      const int flag = CVode(cv, tout, sun.y, &tret, CV_NORMAL);
      check_cvode(flag, "CVode", problem.failure);
      called_since_restart = true;
      if (flag == CV_ROOT_RETURN) {
        std::vector<int> fired(model.event_count(), 0);
        check_cvode(CVodeGetRootInfo(cv, fired.data()), "CVodeGetRootInfo", problem.failure);
        const auto first = static_cast<std::size_t>(std::find_if(fired.begin(), fired.end(), [](int f) { return f != 0; }) -
                                                    fired.begin());
        out.event = PackingEvent{tret, model.event_site(std::min(first, fired.size() - 1))};
        add_counts(cv, out.counts, problem);
        out.counts.rhs_jacobian += problem.jacobian_rhs;
        out.counts.cpu_seconds = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
        return out;
      }
      if (flag == CV_TSTOP_RETURN && !ramp_done) {
        // The ramp's end: restart at order 1 beyond the kink of F(t).
        t = tret;
        add_counts(cv, out.counts, problem);
        check_cvode(CVodeReInit(cv, t, sun.y), "CVodeReInit", problem.failure);
        check_cvode(CVodeSetStopTime(cv, t_end), "CVodeSetStopTime", problem.failure);
        ramp_done = true;
        called_since_restart = false;
        continue;
      }
      t = tout;
    }
    out.samples.push_back(model.sample(tout, y));
  }
  if (called_since_restart) add_counts(cv, out.counts, problem);
  out.counts.rhs_jacobian += problem.jacobian_rhs;
  out.counts.cpu_seconds = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return out;
}

double max_position_difference(const std::vector<PackingSample>& a, const std::vector<PackingSample>& b) {
  double d = 0.0;
  for (std::size_t s = 0; s < std::min(a.size(), b.size()); ++s) {
    if (a[s].ux.size() != b[s].ux.size() || a[s].uy.size() != b[s].uy.size())
      throw Error::internal("samples of different packings compared",
                            {"", "displacements", std::to_string(a[s].ux.size()),
                             std::to_string(b[s].ux.size()) + " discs"});
    for (std::size_t k = 0; k < a[s].ux.size(); ++k)
      d = std::max({d, std::fabs(a[s].ux[k] - b[s].ux[k]), std::fabs(a[s].uy[k] - b[s].uy[k])});
  }
  return d;
}

double relative_l2_difference(const std::vector<double>& a, const std::vector<double>& ref) {
  if (a.size() < ref.size())
    throw Error::internal("responses of different lengths compared",
                          {"", "response", std::to_string(a.size()),
                           ">= " + std::to_string(ref.size()) + " components"});
  double diff = 0.0, norm = 0.0;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    diff += (a[k] - ref[k]) * (a[k] - ref[k]);
    norm += ref[k] * ref[k];
  }
  return std::sqrt(diff / norm);
}

}  // namespace gsr::crosscheck
