// equilibrate: runs a deposit until the five equilibrium tests hold at a check, then
// writes the static packing -- its full state and its microstructure -- to packing.h5.
// Reaching equilibrium.max_steps first is a failure: no artifact, and the message says
// which tests still fail and by how much. With --checkpoint, the relaxation saves where it
// stands every --checkpoint-seconds and an interrupted run goes on from there (the same bits).
#include <cstdio>
#include <optional>
#include <string>

#include "formats/schemas.hpp"
#include "artifact/types.hpp"
#include "core/error.hpp"
#include "core/workflow.hpp"
#include "equilibrium/microstructure_output.hpp"
#include "equilibrium/relax.hpp"
#include "formats/engine_artifact.hpp"
#include "formats/relaxation_checkpoint.hpp"
#include "response/static_finish.hpp"
#include "stage/checkpoint_options.hpp"
#include "stage/progress.hpp"
#include "stage/scaffold.hpp"

// The static finish's Newton tolerance, in mean grain weights: the responses' (overload).
constexpr double kStaticFinishTolerance = 1e-10;

int main(int argc, char** argv) {
  gsr::stage::CheckpointOptions checkpoint;
  const gsr::stage::Spec spec{.name = "equilibrate",
                              .summary = "relax deposit.h5 (--in) to static equilibrium -> packing.h5",
                              .inputs_help = "deposit.h5 written by prepare",
                              .min_inputs = 1,
                              .max_inputs = 1,
                              .add_options = [&](auto& o) {
                                checkpoint.add_to(o,
                                                  "where the relaxation saves its state to go on from after an "
                                                  "interruption (removed when the packing is written)",
                                                  "after every check");
                              },
      .example = "equilibrate --params runs/quick/params/equilibrate.yaml"
                  " --in runs/quick/rain-like/s01/deposit.h5 --out runs/quick/rain-like/s01/packing.h5"};
  return gsr::stage::run(argc, argv, spec, [&](gsr::stage::Context& ctx) {
    const auto params = ctx.load_params<gsr::EquilibrateParams>().equilibrium;
    const auto deposit = gsr::formats::open(ctx.inputs[0], gsr::artifact::kDepositType);
    const gsr::dem::EngineParams model = gsr::dem::read_engine_params(deposit);
    gsr::dem::Engine engine = gsr::dem::read_engine(deposit);
    const auto thresholds = gsr::equilibrium::thresholds_for(params, engine);
    const std::string parameters = gsr::params::canonical_text(gsr::EquilibrateParams{params});
    const auto interval = checkpoint.interval();
    std::optional<gsr::equilibrium::RelaxationCheckpointFile> checkpoints;
    if (!checkpoint.file.empty()) {
      ctx.check_output_path(checkpoint.file, "--checkpoint");
      checkpoints.emplace(checkpoint.file, parameters, deposit, interval);
      ctx.log.info(checkpoints->note());
    }
    gsr::equilibrium::Finisher finisher;
    if (params.static_finish) {
      finisher.kinetic_energy_per_grain =
          params.static_finish->kinetic_energy_over_threshold * thresholds.kinetic_energy_per_grain;
      finisher.retry_after_steps = static_cast<std::uint64_t>(params.static_finish->retry_after_steps);
      finisher.attempt = [&](gsr::dem::Engine& e) {
        const auto f = gsr::response::finish_statically(e, kStaticFinishTolerance);
        ctx.log.info("static finish at step " + std::to_string(e.step_count()) + ": " +
                     (f.applied ? "solved in " + std::to_string(f.polish.iterations) + " Newton iterations (" +
                                      std::to_string(f.drawn_inside_cap) + " springs drawn inside the Coulomb cap)"
                                : "no static state (" + f.why_not + ")"));
        return f.applied;
      };
    }

    // No ETA: the relaxation ends when the five tests hold, which no count of steps
    // foretells (max_steps is only the limit); the line shows which tests still fail.
    gsr::stage::Progress progress("equilibrate " + ctx.inputs[0].parent_path().filename().string() + " steps", 0);
    const auto result = gsr::stage::naming_checkpoint(checkpoint.file, checkpoints && checkpoints->resumes(), [&] {
      return gsr::equilibrium::relax(
        engine, static_cast<std::uint64_t>(params.check_every_steps), static_cast<std::uint64_t>(params.max_steps),
        thresholds, [&](std::uint64_t steps, const std::string& status) {
          char time[32];
          std::snprintf(time, sizeof time, "t = %.4g", engine.time());
          progress.update(steps, progress.due() ? std::string(time) + " (limit " + std::to_string(params.max_steps) +
                                                      " steps), " + status
                                                : std::string());
        },
        params.static_finish ? &finisher : nullptr,
        checkpoints ? checkpoints->checkpoints() : gsr::equilibrium::RelaxCheckpoints{});
    });
    progress.finish(gsr::equilibrium::summary(result.last));
    if (!result.reached)
      throw gsr::Error::internal("no equilibrium within equilibrium.max_steps = " + std::to_string(params.max_steps) +
                                     " steps; " + gsr::equilibrium::summary(result.last),
                                 {.file = ctx.inputs[0].string()});

    gsr::artifact::ArtifactWriter out(ctx.output, gsr::artifact::kPackingType,
                                      {.stage = "equilibrate",
                                       .parameters = parameters,
                                       .seed = deposit.unsigned_integer("seed"),
                                       .inputs = {ctx.inputs[0]}});
    out.attribute("preparation", deposit.choice("preparation", gsr::kPreparations));
    out.attribute("sample", deposit.integer("sample"));
    out.attribute("deposition_steps", deposit.unsigned_integer("deposition_steps"));
    out.attribute("relaxation_steps", result.steps);
    out.attribute("steps_to_equilibrium", deposit.unsigned_integer("deposition_steps") + result.steps);
    gsr::dem::write_engine_params(out, model);
    gsr::dem::write_snapshot(out, engine.snapshot());
    const std::string summary = gsr::equilibrium::write_microstructure(out, engine);
    out.commit();
    if (checkpoints) checkpoints->remove();
    ctx.log.info("equilibrium after " + std::to_string(result.steps) + " steps: " + summary);
    if (params.static_finish)
      ctx.log.info(std::string(result.finishes_applied ? "ended by the static finish" : "ended by the dynamics") +
                   " (" + std::to_string(result.finish_attempts) + " attempts, " + std::to_string(result.trial_steps) +
                   " steps of discarded trials)");
  });
}
