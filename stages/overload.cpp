// overload: the response of one equilibrated packing (--in packing.h5) to a localized
// force F0 on a top grain, for every load point across the width, in one load direction
// -> response-<direction>.h5. Methods, audit and sum rules: lib/response/overload.hpp and
// docs/response.md. --threads only changes how many load points run at once, never the
// artifact's bytes.
#include <chrono>
#include <cstdio>

#include "formats/packing_artifact.hpp"
#include "formats/schemas.hpp"
#include "artifact/types.hpp"
#include "core/error.hpp"
#include "core/workflow.hpp"
#include "formats/engine_artifact.hpp"
#include "formats/response_artifact.hpp"
#include "response/response_study.hpp"
#include "stage/scaffold.hpp"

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
    const auto packing = gsr::formats::open(ctx.inputs[0], gsr::artifact::kPackingType);
    const gsr::dem::EngineParams model = gsr::dem::read_engine_params(packing);
    const gsr::dem::EngineSnapshot snapshot = gsr::dem::read_snapshot(packing);
    (void)gsr::dem::read_engine(packing);  // the engine's checks of the snapshot, naming the file, before any work
    if (threads < 1 || threads > 1024)
      throw gsr::Error::input("thread count out of range",
                              {.key = "--threads", .value = std::to_string(threads), .expected = "1 to 1024"});

    gsr::check_overload(params.overload, ctx.params_file.string());
    gsr::response::require_equilibrium(snapshot, model, params.equilibrium, file);
    const auto start = std::chrono::steady_clock::now();
    // Every load point, the linearity check, the audited load points.
    const auto total = static_cast<std::size_t>(
        params.overload.load_points_per_sample + 1 +
        (params.overload.dynamic_audit ? params.overload.dynamic_audit->load_points : 0));
    std::size_t finished = 0;
    const gsr::response::ResponseStudy r = gsr::response::study_response(
        snapshot, model, params.overload, params.equilibrium, params.direction_deg, static_cast<unsigned>(threads),
        [&](const std::string& what, std::uint32_t grain) {
          const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          ctx.log.info("load point " + what + " done (" + std::to_string(++finished) + "/" + std::to_string(total) +
                       ", " + std::to_string(static_cast<int>(s)) + " s), grain " + std::to_string(grain));
        });
    gsr::artifact::ArtifactWriter out(ctx.output, gsr::response::kResponseType,
                                      {.stage = "overload",
                                       .parameters = gsr::params::canonical_text(params),
                                       .seed = packing.unsigned_integer("seed"),
                                       .inputs = {ctx.inputs[0]}});
    out.attribute("preparation", packing.choice("preparation", gsr::kPreparations));
    out.attribute("sample", packing.integer("sample"));
    out.attribute("method", params.overload.method);
    out.attribute("direction_deg", params.direction_deg);
    out.attribute("force", r.load.force);
    out.attribute("force_over_mean_weight", params.overload.force_over_mean_weight);
    out.attribute("mean_grain_weight", r.ref.mean_weight);
    out.attribute("width", r.ref.snapshot.width);
    const gsr::equilibrium::PackingMicrostructure micro = gsr::equilibrium::read_microstructure(packing);
    out.attribute("layer_thickness", micro.h);
    out.attribute("mean_diameter", micro.d_mean);
    gsr::response::write_response(out, r.ref, r.loads, r.half, r.linearity);
    if (params.overload.dynamic_audit) gsr::response::write_dynamic_audit(out, r.audited, r.audit_difference, r.dynamic);
    out.commit();

    std::size_t excluded = 0;
    std::uint64_t sliding = 0;
    for (const auto& l : r.loads) {
      excluded += l.audit.linear() ? 0 : 1;
      sliding += l.audit.sliding_contacts;
      if (!l.audit.linear()) ctx.log.info("load point on grain " + std::to_string(l.point.disc) + " excluded: " + l.audit.reasons());
    }
    char text[200];
    std::snprintf(text, sizeof text, "%zu load points, %zu left the linear regime, %llu sliding contacts; linearity %.2e (tolerance %.2e)",
                  r.loads.size(), excluded, static_cast<unsigned long long>(sliding), r.linearity.relative_difference,
                  r.linearity.tolerance);
    ctx.log.info(text);
    for (std::size_t k = 0; k < r.audited.size(); ++k) {
      const auto& a = r.dynamic[k].audit;
      std::snprintf(text, sizeof text,
                    "dynamic audit of load point %zu: differs from the static response by %.2e, %llu sliding contacts, %s",
                    r.audited[k], r.audit_difference[k],
                    static_cast<unsigned long long>(a.sliding_contacts), a.linear() ? "linear" : a.reasons().c_str());
      ctx.log.info(text);
    }
  });
}
