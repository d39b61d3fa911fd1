#include "response/response_study.hpp"

#include "core/error.hpp"
#include "equilibrium/criteria.hpp"
#include "response/load_points.hpp"

namespace gsr::response {

void require_equilibrium(const dem::EngineSnapshot& snapshot, const dem::EngineParams& model,
                         const EquilibriumParams& equilibrium, const std::string& file) {
  dem::Engine engine(snapshot, model);
  const auto thresholds = equilibrium::thresholds_for(equilibrium, engine);
  // The contact changes are those of the last check period, kept in the snapshot.
  const dem::ContactChanges changes = engine.take_contact_changes();
  const auto tests = equilibrium::evaluate(equilibrium::observe(engine, changes, thresholds.min_contacts), thresholds);
  if (!equilibrium::all_hold(tests))
    throw Error::input("the packing is not in equilibrium by this workflow's tests: " + equilibrium::summary(tests),
                       {.file = file, .expected = "a packing that passes the equilibrium tests"});
}

ResponseStudy study_response(const dem::EngineSnapshot& snapshot, const dem::EngineParams& model,
                             const OverloadParams& overload, const EquilibriumParams& equilibrium,
                             double direction_deg, unsigned threads,
                             const std::function<void(const std::string&, std::uint32_t)>& done) {
  ResponseStudy r;
  const auto designated = static_cast<std::size_t>(overload.figure7_load_point);
  r.ref = make_reference(snapshot, model, kPolishToleranceOverWeight);
  r.points = choose_load_points(r.ref.snapshot, static_cast<std::size_t>(overload.load_points_per_sample));
  r.load = {.method = overload.method,
            .force = overload.force_over_mean_weight * r.ref.mean_weight,
            .direction_deg = direction_deg,
            .ramp_steps = overload.ramp_steps,
            .equilibrium = equilibrium,
            .polish_tolerance_over_weight = kPolishToleranceOverWeight};
  // Tasks: every load point, the designated one at F0/2, the audited ones dynamically.
  std::vector<OverloadTask> tasks;
  for (const auto& p : r.points) tasks.push_back({p, r.load});
  OverloadSpec half = r.load;
  half.force = 0.5 * r.load.force;
  tasks.push_back({r.points[designated], half});
  if (overload.dynamic_audit) {
    r.audited = audited_load_points(r.points.size(), static_cast<std::size_t>(overload.dynamic_audit->load_points));
    OverloadSpec dynamic = r.load;
    dynamic.method = "dynamic";
    for (std::size_t k : r.audited) tasks.push_back({r.points[k], dynamic});
  }
  const std::size_t n = r.points.size();
  auto results = run_overloads(r.ref, tasks, threads, [&](std::size_t k) {
    if (!done) return;
    const std::string what = k < n    ? std::to_string(k)
                             : k == n ? std::to_string(designated) + " (F0/2)"
                                      : std::to_string(r.audited[k - n - 1]) + " (dynamic audit)";
    done(what, tasks[k].point.disc);
  });
  r.loads.assign(results.begin(), results.begin() + static_cast<std::ptrdiff_t>(n));
  r.half = results[n];
  r.dynamic.assign(results.begin() + static_cast<std::ptrdiff_t>(n + 1), results.end());
  for (std::size_t k = 0; k < r.audited.size(); ++k)
    r.audit_difference.push_back(response_difference(r.ref, r.loads[r.audited[k]], r.dynamic[k]));
  r.linearity = {.load_point = static_cast<std::uint32_t>(designated),
                 .relative_difference = linearity_difference(r.ref, r.loads[designated], r.half),
                 .tolerance = overload.linearity_tolerance};
  if (!r.linearity.holds()) r.loads[designated].audit.linearity_failed = true;
  return r;
}

}  // namespace gsr::response
