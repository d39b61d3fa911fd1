// Reference trajectory of the two-disc collision with SUNDIALS CVODE (BDF, Newton iteration,
// dense direct linear solver with a difference-quotient Jacobian), to cross-check the
// engine's fixed-step schemes. Every discontinuity of the contact law (contact opening
// and closing, the start and end of clipping, stick -> slip and slip -> stick) is located
// with CVODE's root finding; the integration stops there and restarts (CVodeReInit) in the
// new regime, so no step ever straddles a discontinuity.
#pragma once

#include <array>
#include <vector>

#include "crosscheck/two_disc_model.hpp"

namespace gsr::crosscheck {

struct CvodeSettings {
  double rtol = 1e-10;
  double atol = 1e-12;  // scalar, on every component
  long max_steps = 1000000;     // per call of CVode
  std::size_t max_events = 1000;  // regime changes before giving up (chattering)
};

// The state at one output time, in the engine's terms.
struct TrajectorySample {
  double t = 0.0;
  std::array<DiscState, 2> disc{};
  Regime regime = Regime::apart;
  double xi = 0.0;             // tangential spring (-f_t / k_t)
  double f_n = 0.0, f_t = 0.0;  // contact force on disc 1 along n and t
  double delta = 0.0;          // overlap (negative: gap)
};

struct RegimeChange {
  double t = 0.0;
  Regime from = Regime::apart, to = Regime::apart;
};

// Work of the integrator, summed over all restarts.
struct CvodeCounts {
  long steps = 0;
  long rhs = 0;           // right-hand-side evaluations by the integrator
  long rhs_jacobian = 0;  // ... by the difference-quotient Jacobian
  long jacobians = 0;
  long root_evals = 0;    // event-function evaluations
  long restarts = 0;      // CVodeReInit calls
  long total_rhs() const { return rhs + rhs_jacobian; }
};

struct CvodeTrajectory {
  std::vector<TrajectorySample> samples;  // one per requested time
  std::vector<RegimeChange> changes;      // in time order
  CvodeCounts counts;
};

// Integrates from t = 0 and samples at `times` (non-decreasing, >= 0). Throws
// gsr::Error::input for bad settings or times, gsr::Error::internal if CVODE fails.
CvodeTrajectory integrate_cvode(const TwoDiscSetup& setup, const std::vector<double>& times,
                                const CvodeSettings& settings = {});

// The sample of a model state (shared with the other integrators of the cross-check).
TrajectorySample sample_of(const TwoDiscModel& model, Mode mode, double t, const double* y);

}  // namespace gsr::crosscheck
