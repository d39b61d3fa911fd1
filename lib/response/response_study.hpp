// One response of a packing, as the overload stage computes it: the polished reference,
// every load point of one direction by the workflow's method, the linearity check (the
// designated load point again at F0/2) and the dynamic audit (some load points again by
// the dynamic method). docs/response.md.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/workflow.hpp"
#include "response/overload.hpp"

namespace gsr::response {

// The reference state is polished until the force residual is this fraction of the mean
// grain weight per grain; the overloads are polished to the same (docs/response.md).
inline constexpr double kPolishToleranceOverWeight = 1e-10;

struct ResponseStudy {
  Reference ref;
  std::vector<LoadPoint> points;
  OverloadSpec load;                           // F0 and the method of every load point
  std::vector<OverloadResult> loads;           // one per load point
  OverloadResult half;                         // the designated load point at F0/2
  LinearityCheck linearity;
  std::vector<std::size_t> audited;            // load points also run by the dynamic method
  std::vector<OverloadResult> dynamic;         // their dynamic results
  std::vector<double> audit_difference;        // static against dynamic, per audited point
};

// Throws gsr::Error::input (naming `file`) when the packing does not pass the five
// equilibrium tests of `equilibrium` as it was stored.
void require_equilibrium(const dem::EngineSnapshot& snapshot, const dem::EngineParams& model,
                         const EquilibriumParams& equilibrium, const std::string& file);

// done(what, grain) after each overload ("3", "2 (F0/2)", "0 (dynamic audit)"); threads
// only changes how many run at once, never a result.
ResponseStudy study_response(const dem::EngineSnapshot& snapshot, const dem::EngineParams& model,
                             const OverloadParams& overload, const EquilibriumParams& equilibrium,
                             double direction_deg, unsigned threads,
                             const std::function<void(const std::string& what, std::uint32_t grain)>& done = {});

}  // namespace gsr::response
