// prepare: builds one sample's initial state -- rain-like (grains on a grid, released
// with random velocities) or grain-by-grain (the deposition, grain after grain) -- and
// writes it, with the model, to deposit.h5.
#include "core/error.hpp"
#include "core/rng.hpp"
#include "dem/checkpoint.hpp"
#include "prep/grain_by_grain.hpp"
#include "prep/model.hpp"
#include "prep/rain_like.hpp"
#include "stage/progress.hpp"
#include "stage/scaffold.hpp"

int main(int argc, char** argv) {
  std::int64_t sample = 0;
  const gsr::stage::Spec spec{
      .name = "prepare",
      .summary = "initial state of one sample (rain-like or grain-by-grain) -> deposit.h5",
      .max_inputs = 0,
      .add_options = [&](auto& o) {
        o.add_options()("sample", gsr::stage::po::value(&sample)->required(), "sample number (1, 2, ...)");
      },
      .example = "prepare --params runs/quick/params/prepare-grain-by-grain.yaml --sample 1"
                  " --out runs/quick/grain-by-grain/s01/deposit.h5"};
  return gsr::stage::run(argc, argv, spec, [&](gsr::stage::Context& ctx) {
    const auto params = ctx.load_params<gsr::PrepareParams>();
    if (sample < 1) throw gsr::Error::input("sample numbers start at 1", {.key = "--sample", .value = std::to_string(sample)});
    gsr::dem::EngineSnapshot snapshot;
    gsr::dem::EngineParams model;
    std::uint64_t steps = 0;
    if (params.preparation == "rain-like") {
      if (!params.rain_like) throw gsr::Error::input("missing section", {.file = ctx.params_file.string(), .key = "rain_like"});
      const gsr::dem::Packing start = gsr::prep::rain_like_start(params, sample);
      model = gsr::prep::engine_params(params.grains, params.contact, params.integrator, start);
      snapshot = gsr::dem::Engine(start, model).snapshot();
    } else {
      if (!params.grain_by_grain)
        throw gsr::Error::input("missing section", {.file = ctx.params_file.string(), .key = "grain_by_grain"});
      // Every grain of the pile is integrated at every step: the k-th grain costs about k
      // (work ~ k^2); held buried grains make the cost per grain about constant.
      const double work_exponent = params.grain_by_grain->hold ? 1.0 : 2.0;
      gsr::stage::Progress progress("prepare " + gsr::sample_tag(sample) + " grain-by-grain",
                                    static_cast<std::uint64_t>(params.grains.count), work_exponent);
      auto result = gsr::prep::grain_by_grain(params, sample, [&](std::int64_t placed, std::uint64_t step) {
        progress.update(static_cast<std::uint64_t>(placed), "step " + std::to_string(step));
      });
      progress.finish();
      snapshot = std::move(result.snapshot);
      model = result.params;
      steps = result.steps;
      // What the deposition cost: the discs the engine integrated, on average per step.
      ctx.log.info("grain-by-grain: " + std::to_string(steps) + " steps, " +
                   std::to_string(steps ? result.disc_steps / steps : 0) +
                   " discs per step on average, " + std::to_string(result.held_at_end) + " grains held at the end, " +
                   std::to_string(result.releases) + " releases of held grains before it");
    }
    const std::uint64_t seed = gsr::derive_seed(static_cast<std::uint64_t>(params.seed),
                                                {params.preparation, gsr::sample_tag(sample)});
    gsr::artifact::ArtifactWriter out(ctx.output, {"gsr.deposit", 1},
                                      {.stage = "prepare", .parameters = gsr::params::canonical_text(params), .seed = seed});
    out.attribute("preparation", params.preparation);
    out.attribute("sample", sample);
    out.attribute("deposition_steps", steps);
    gsr::dem::write_engine_params(out, model);
    gsr::dem::write_snapshot(out, snapshot);
    out.commit();
    ctx.log.info("wrote " + ctx.output.string() + " (" + std::to_string(snapshot.radius.size()) + " discs, " +
                 std::to_string(steps) + " deposition steps)");
  });
}
