// Reference trajectory of a packing overload (packing_model.hpp) with SUNDIALS CVODE: BDF,
// Newton iteration, and either a dense direct solver with CVODE's difference-quotient
// Jacobian or KLU on a sparse Jacobian made by grouped difference quotients (the same
// quotients, fewer RHS calls: columns that touch disjoint rows share one call).
//
// The comparison is restricted to a window WITHOUT events: the root functions watch every
// change of the contact-law regime (a contact opening, its normal force clipping, its
// spring reaching the Coulomb cap, a candidate pair closing). If one fires the run stops
// there and reports it; nothing is integrated past it. The end of the load ramp (a kink
// of F(t)) is a stop time at which the integration restarts at order 1.
#pragma once

#include <optional>
#include <vector>

#include "crosscheck/packing_model.hpp"

namespace gsr::crosscheck {

enum class PackingLinearSolver { dense, sparse };

struct PackingCvodeSettings {
  double rtol = 1e-9;
  // Absolute tolerance of each component: rtol x atol_factor x its natural scale
  // (PackingModel::component_scales: overlap under a grain weight, over t_c, over R_min).
  double atol_factor = 1.0;
  long max_steps = 1000000;  // per call of CVode
  PackingLinearSolver solver = PackingLinearSolver::dense;
  // BDF stability limit detection (CVodeSetStabLimDet): orders 3-5 are unstable near the
  // imaginary axis, where the packing's weakly damped (tangential) modes sit.
  bool stability_limit_detection = false;
  int max_order = 5;
};

struct PackingEvent {
  double t = 0.0;
  EventSite site;
};

struct PackingCvodeCounts {
  long steps = 0;
  long rhs = 0;           // by the integrator
  long rhs_jacobian = 0;  // by the difference-quotient Jacobians
  long jacobians = 0;
  long root_evals = 0;
  long error_test_failures = 0;
  long newton_failures = 0;  // nonlinear solver convergence failures
  double cpu_seconds = 0.0;
  long total_rhs() const { return rhs + rhs_jacobian; }
};

struct PackingCvodeRun {
  std::vector<PackingSample> samples;  // the requested times before the event, if any
  std::optional<PackingEvent> event;   // the first regime change, where the run stopped
  PackingCvodeCounts counts;
};

// Integrates from t = 0, sampling at `times` (non-decreasing, >= 0). Throws
// gsr::Error::input for bad settings or times, gsr::Error::internal if CVODE fails.
PackingCvodeRun integrate_packing(const PackingModel& model, const std::vector<double>& times,
                                  const PackingCvodeSettings& settings = {});

// Largest difference of the displacements (x and y) over the mobile discs and the samples
// both runs have (a run stopped by an event has fewer).
double max_position_difference(const std::vector<PackingSample>& a, const std::vector<PackingSample>& b);

// Relative L2 difference |a - ref| / |ref| of two responses (e.g. bottom force changes),
// over ref's components; a must have at least as many.
double relative_l2_difference(const std::vector<double>& a, const std::vector<double>& ref);

}  // namespace gsr::crosscheck
