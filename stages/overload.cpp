// overload: the response of one equilibrated packing (--in packing.h5) to a localized
// force F0 on a top grain, for every load point across the width, in one load direction
// -> response-<direction>.h5. Methods, audit and sum rules: lib/response/overload.hpp and
// docs/response.md. --threads only changes how many load points run at once, never the
// artifact's bytes.
#include <chrono>
#include <cstdio>

#include "artifact/types.hpp"
#include "core/error.hpp"
#include "core/workflow.hpp"
#include "formats/engine_artifact.hpp"
#include "equilibrium/criteria.hpp"
#include "formats/response_artifact.hpp"
#include "stage/scaffold.hpp"

namespace {

// The packing must pass the five equilibrium tests of this workflow as it was stored
// (the contact changes are those of the last check period, kept in the snapshot).
void require_equilibrium(const gsr::dem::EngineSnapshot& snapshot, const gsr::dem::EngineParams& model,
                         const gsr::EquilibriumParams& params, const std::string& file) {
  gsr::dem::Engine engine(snapshot, model);
  const auto thresholds = gsr::equilibrium::thresholds_for(params, engine);
  const gsr::dem::ContactChanges changes = engine.take_contact_changes();
  const auto tests =
      gsr::equilibrium::evaluate(gsr::equilibrium::observe(engine, changes, thresholds.min_contacts), thresholds);
  if (!gsr::equilibrium::all_hold(tests))
    throw gsr::Error::input("the packing is not in equilibrium by this workflow's tests: " +
                                gsr::equilibrium::summary(tests),
                            {.file = file, .expected = "a packing that passes the equilibrium tests"});
}

}  // namespace

int main(int argc, char** argv) {
  std::int64_t threads = 1;
  const gsr::stage::Spec spec{
      .name = "overload",
      .summary = "responses of packing.h5 (--in) to a localized force at each load point -> response-<dir>.h5",
      .inputs_help = "packing.h5 written by equilibrate",
      .min_inputs = 1,
      .max_inputs = 1,
      .add_options = [&](auto& o) {
        o.add_options()("threads", gsr::stage::po::value(&threads)->default_value(1),
                        "load points run at once (the artifact does not depend on it)");
      },
      .example = "overload --params runs/quick/params/overload-0deg.yaml"
                  " --in runs/quick/rain-like/s01/packing.h5 --out runs/quick/rain-like/s01/response-0deg.h5"};
  return gsr::stage::run(argc, argv, spec, [&](gsr::stage::Context& ctx) {
    const auto params = ctx.load_params<gsr::OverloadStageParams>();
    const std::string file = ctx.inputs[0].string();
    const auto packing = gsr::artifact::ArtifactReader::open(ctx.inputs[0], gsr::artifact::kPackingType);
    const gsr::dem::EngineParams model = gsr::dem::read_engine_params(packing);
    const gsr::dem::EngineSnapshot snapshot = gsr::dem::read_snapshot(packing);
    if (threads < 1 || threads > 1024)
      throw gsr::Error::input("thread count out of range",
                              {.key = "--threads", .value = std::to_string(threads), .expected = "1 to 1024"});

    gsr::check_overload(params.overload, ctx.params_file.string());
    const auto designated = static_cast<std::size_t>(params.overload.figure7_load_point);
    require_equilibrium(snapshot, model, params.equilibrium, file);
    const double polish_tolerance = 1e-10;  // of the mean grain weight, per grain
    const gsr::response::Reference ref = gsr::response::make_reference(snapshot, model, polish_tolerance);
    const auto points = gsr::response::choose_load_points(
        ref.snapshot, static_cast<std::size_t>(params.overload.load_points_per_sample));

    gsr::response::OverloadSpec load{.method = params.overload.method,
                                     .force = params.overload.force_over_mean_weight * ref.mean_weight,
                                     .direction_deg = params.direction_deg,
                                     .ramp_steps = params.overload.ramp_steps,
                                     .equilibrium = params.equilibrium,
                                     .polish_tolerance_over_weight = polish_tolerance};
    std::vector<gsr::response::OverloadTask> tasks;
    for (const auto& p : points) tasks.push_back({p, load});
    gsr::response::OverloadSpec half = load;
    half.force = 0.5 * load.force;
    tasks.push_back({points[designated], half});  // the linearity check
    // The dynamic audit of the static method: the same load points by the dynamic method.
    std::vector<std::size_t> audited;
    if (params.overload.dynamic_audit) {
      audited = gsr::response::audited_load_points(points.size(),
                                                   static_cast<std::size_t>(params.overload.dynamic_audit->load_points));
      gsr::response::OverloadSpec dynamic = load;
      dynamic.method = "dynamic";
      for (std::size_t k : audited) tasks.push_back({points[k], dynamic});
    }

    const auto start = std::chrono::steady_clock::now();
    std::size_t finished = 0;
    const auto results = gsr::response::run_overloads(ref, tasks, static_cast<unsigned>(threads), [&](std::size_t k) {
      ++finished;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const auto& a = tasks[k];
      const std::string what = k < points.size()    ? std::to_string(k)
                               : k == points.size() ? std::to_string(designated) + " (F0/2)"
                                                    : std::to_string(audited[k - points.size() - 1]) + " (dynamic audit)";
      ctx.log.info("load point " + what + " done (" + std::to_string(finished) + "/" + std::to_string(tasks.size()) + ", " +
                   std::to_string(static_cast<int>(s)) + " s), grain " + std::to_string(a.point.disc));
    });
    const auto first_audit = results.begin() + static_cast<std::ptrdiff_t>(points.size() + 1);
    std::vector<gsr::response::OverloadResult> loads(results.begin(), first_audit - 1);
    const gsr::response::OverloadResult& half_result = *(first_audit - 1);
    const std::vector<gsr::response::OverloadResult> dynamic(first_audit, results.end());
    std::vector<double> audit_difference;
    for (std::size_t k = 0; k < audited.size(); ++k)
      audit_difference.push_back(gsr::response::response_difference(ref, loads[audited[k]], dynamic[k]));
    const gsr::response::LinearityCheck linearity{
        .load_point = static_cast<std::uint32_t>(designated),
        .relative_difference = gsr::response::linearity_difference(ref, loads[designated], half_result),
        .tolerance = params.overload.linearity_tolerance};

    if (!linearity.holds()) loads[designated].audit.linearity_failed = true;

    gsr::artifact::ArtifactWriter out(ctx.output, gsr::response::kResponseType,
                                      {.stage = "overload",
                                       .parameters = gsr::params::canonical_text(params),
                                       .seed = packing.unsigned_integer("seed"),
                                       .inputs = {ctx.inputs[0]}});
    out.attribute("preparation", packing.choice("preparation", gsr::kPreparations));
    out.attribute("sample", packing.integer("sample"));
    out.attribute("method", params.overload.method);
    out.attribute("direction_deg", params.direction_deg);
    out.attribute("force", load.force);
    out.attribute("force_over_mean_weight", params.overload.force_over_mean_weight);
    out.attribute("mean_grain_weight", ref.mean_weight);
    out.attribute("width", ref.snapshot.width);
    out.attribute("layer_thickness", packing.doubles("microstructure/h").at(0));
    out.attribute("mean_diameter", packing.doubles("microstructure/d_mean").at(0));
    gsr::response::write_response(out, ref, loads, half_result, linearity);
    if (params.overload.dynamic_audit) gsr::response::write_dynamic_audit(out, audited, audit_difference, dynamic);
    out.commit();

    std::size_t excluded = 0;
    std::uint64_t sliding = 0;
    for (const auto& r : loads) {
      excluded += r.audit.linear() ? 0 : 1;
      sliding += r.audit.sliding_contacts;
      if (!r.audit.linear()) ctx.log.info("load point on grain " + std::to_string(r.point.disc) + " excluded: " + r.audit.reasons());
    }
    char text[200];
    std::snprintf(text, sizeof text, "%zu load points, %zu left the linear regime, %llu sliding contacts; linearity %.2e (tolerance %.2e)",
                  loads.size(), excluded, static_cast<unsigned long long>(sliding), linearity.relative_difference,
                  linearity.tolerance);
    ctx.log.info(text);
    for (std::size_t k = 0; k < audited.size(); ++k) {
      const auto& a = dynamic[k].audit;
      std::snprintf(text, sizeof text,
                    "dynamic audit of load point %zu: differs from the static response by %.2e, %llu sliding contacts, %s",
                    audited[k], audit_difference[k],
                    static_cast<unsigned long long>(a.sliding_contacts), a.linear() ? "linear" : a.reasons().c_str());
      ctx.log.info(text);
    }
  });
}
