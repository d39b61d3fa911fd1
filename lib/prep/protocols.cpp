#include "prep/protocols.hpp"

#include "core/error.hpp"
#include "prep/grain_by_grain.hpp"
#include "prep/model.hpp"
#include "prep/rain_like.hpp"

namespace gsr::prep {

namespace {

Deposit rain_like(const PrepareParams& params, std::int64_t sample, const ProgressReport&, const DepositionCheckpoints&) {
  const dem::Packing start = rain_like_start(params, sample);
  Deposit d;
  d.model = engine_params(params.grains, params.contact, params.integrator, start);
  d.snapshot = dem::Engine(start, d.model).snapshot();
  return d;
}

ProgressReport grain_by_grain_units(const PrepareParams& params) {
  // Every grain of the pile is integrated at every step: the k-th grain costs about k
  // (work ~ k^2). With buried grains held, a grain costs less while the pile is thinner
  // than the hold depth: the time to grain k of a paper-scale deposition grows like
  // k^1.3 (from k = 670 to 3600, docs/preparation.md).
  return {.total = static_cast<std::uint64_t>(params.grains.count),
          .work_exponent = params.grain_by_grain && params.grain_by_grain->hold ? 1.3 : 2.0};
}

Deposit grain_by_grain_deposit(const PrepareParams& params, std::int64_t sample, const ProgressReport& progress,
                               const DepositionCheckpoints& checkpoints) {
  GrainByGrainResult r = grain_by_grain(
      params, sample,
      [&](std::int64_t placed, std::uint64_t step) {
        if (progress.update) progress.update(static_cast<std::uint64_t>(placed), "step " + std::to_string(step));
      },
      checkpoints);
  Deposit d{std::move(r.snapshot), r.params, r.steps, {}};
  d.cost_note = "grain-by-grain: " + std::to_string(r.steps) + " steps, " +
                std::to_string(r.steps ? r.disc_steps / r.steps : 0) + " discs per step on average, " +
                std::to_string(r.held_at_end) + " grains held at the end, " + std::to_string(r.releases) +
                " releases of held grains before it" +
                (r.wakes ? ", " + std::to_string(r.wakes) + " held grains set free by a grain placed near them" : "");
  return d;
}

}  // namespace

const std::vector<Protocol>& protocols() {
  static const std::vector<Protocol> all = {
      {.name = "rain-like", .section = "rain_like",
       .has_section = [](const PrepareParams& p) { return p.rain_like.has_value(); },
       .progress_units = [](const PrepareParams&) { return ProgressReport{}; },
       .run = rain_like},
      {.name = "grain-by-grain", .section = "grain_by_grain",
       .has_section = [](const PrepareParams& p) { return p.grain_by_grain.has_value(); },
       .progress_units = grain_by_grain_units,
       .run = grain_by_grain_deposit},
  };
  return all;
}

const Protocol& protocol_for(const PrepareParams& params, const std::string& file) {
  for (const Protocol& p : protocols()) {
    if (p.name != params.preparation) continue;
    if (!p.has_section(params)) throw Error::input("missing section", {.file = file, .key = p.section});
    return p;
  }
  std::string names;
  for (const Protocol& p : protocols()) names += (names.empty() ? "" : ", ") + p.name;
  throw Error::input("no preparation protocol of that name",
                     {.file = file, .key = "preparation", .value = params.preparation, .expected = "one of " + names});
}

}  // namespace gsr::prep
