// prepare: builds one sample's initial state by the protocol the parameters name
// (prep/protocols.hpp: rain-like, grain-by-grain) and writes it, with the model, to
// deposit.h5. With --checkpoint, a grain-by-grain deposition saves where it stands every
// --checkpoint-seconds and an interrupted run goes on from there (the same bits).
#include <optional>
#include <string>

#include "artifact/types.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "formats/deposition_checkpoint.hpp"
#include "formats/engine_artifact.hpp"
#include "prep/protocols.hpp"
#include "stage/checkpoint_options.hpp"
#include "stage/progress.hpp"
#include "stage/scaffold.hpp"

int main(int argc, char** argv) {
  std::int64_t sample = 0;
  gsr::stage::CheckpointOptions checkpoint;
  const gsr::stage::Spec spec{
      .name = "prepare",
      .summary = "initial state of one sample (rain-like or grain-by-grain) -> deposit.h5",
      .max_inputs = 0,
      .add_options = [&](auto& o) {
        o.add_options()("sample", gsr::stage::po::value(&sample)->required(), "sample number (1, 2, ...)");
        checkpoint.add_to(o,
                          "grain-by-grain: where the deposition saves its state to go on from after an "
                          "interruption (removed when the deposit is written)",
                          "after every grain");
      },
      .example = "prepare --params runs/quick/params/prepare-grain-by-grain.yaml --sample 1"
                  " --out runs/quick/grain-by-grain/s01/deposit.h5"};
  return gsr::stage::run(argc, argv, spec, [&](gsr::stage::Context& ctx) {
    const auto params = ctx.load_params<gsr::PrepareParams>();
    if (sample < 1) throw gsr::Error::input("sample numbers start at 1", {.key = "--sample", .value = std::to_string(sample)});
    const gsr::prep::Protocol& protocol = gsr::prep::protocol_for(params, ctx.params_file.string());
    const auto interval = checkpoint.interval();
    const std::uint64_t seed = gsr::derive_seed(static_cast<std::uint64_t>(params.seed),
                                                {params.preparation, gsr::sample_tag(sample)});
    std::optional<gsr::prep::DepositionCheckpointFile> checkpoints;
    if (!checkpoint.file.empty()) {
      ctx.check_output_path(checkpoint.file, "--checkpoint");
      checkpoints.emplace(checkpoint.file, params, sample, seed, interval);
      ctx.log.info(checkpoints->note());
    }

    gsr::prep::ProgressReport units = protocol.progress_units(params);
    std::optional<gsr::stage::Progress> progress;
    if (units.total > 0) {
      progress.emplace("prepare " + gsr::sample_tag(sample) + " " + protocol.name, units.total, units.work_exponent);
      units.update = [&](std::uint64_t done, const std::string& note) { progress->update(done, note); };
    }
    const gsr::prep::Deposit deposit = gsr::stage::naming_checkpoint(
        checkpoint.file, checkpoints && checkpoints->resumes(),
        [&] { return protocol.run(params, sample, units, checkpoints ? checkpoints->checkpoints() : gsr::prep::DepositionCheckpoints{}); });
    if (progress) progress->finish();
    if (!deposit.cost_note.empty()) ctx.log.info(deposit.cost_note);

    gsr::artifact::ArtifactWriter out(ctx.output, gsr::artifact::kDepositType,
                                      {.stage = "prepare", .parameters = gsr::params::canonical_text(params), .seed = seed});
    out.attribute("preparation", params.preparation);
    out.attribute("sample", sample);
    out.attribute("deposition_steps", deposit.steps);
    gsr::dem::write_engine_params(out, deposit.model);
    gsr::dem::write_snapshot(out, deposit.snapshot);
    out.commit();
    if (checkpoints) checkpoints->remove();
    ctx.log.info("wrote " + ctx.output.string() + " (" + std::to_string(deposit.snapshot.radius.size()) +
                 " discs, " + std::to_string(deposit.steps) + " deposition steps)");
  });
}
