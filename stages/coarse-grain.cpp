// coarse-grain: the bottom stress response profiles sigma_zz(x), sigma_xz(x) of one
// preparation and load direction from the response-<dir>.h5 of all its samples (--in ...)
// -> profile-<dir>.h5, by the paper's window sum (lib/analysis/coarse_grain.hpp). Only
// the overloads the audit kept in the linear regime enter; the excluded count is recorded.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "formats/schemas.hpp"
#include "analysis/coarse_grain.hpp"
#include "artifact/types.hpp"
#include "core/error.hpp"
#include "core/workflow.hpp"
#include "formats/profile_artifact.hpp"
#include "formats/response_artifact.hpp"
#include "stage/scaffold.hpp"

int main(int argc, char** argv) {
  bool all_overloads = false;
  const gsr::stage::Spec spec{.name = "coarse-grain",
                              .summary = "stress response profiles of one preparation and direction -> profile-<dir>.h5",
                              .inputs_help = "response-<dir>.h5 of every sample (same preparation and direction)",
                              .min_inputs = 1,
                              .add_options = [&](auto& o) {
                                o.add_options()("all-overloads", gsr::stage::po::bool_switch(&all_overloads),
                                                "diagnostic: keep the overloads flagged non-linear too");
                              },
      .example = "coarse-grain --params runs/quick/params/coarse-grain.yaml"
                  " --in runs/quick/rain-like/s0*/response-0deg.h5 --out runs/quick/rain-like/profile-0deg.h5"};
  return gsr::stage::run(argc, argv, spec, [&](gsr::stage::Context& ctx) {
    const auto params = ctx.load_params<gsr::CoarseGrainStageParams>().coarse_grain;
    std::vector<gsr::analysis::SampleResponses> samples;
    std::string preparation;
    double direction = 0.0, h_sum = 0.0, d_sum = 0.0, width = 0.0;
    std::uint64_t excluded = 0, total = 0;
    std::vector<std::int64_t> sample_numbers;
    for (std::size_t f = 0; f < ctx.inputs.size(); ++f) {
      const auto in = gsr::formats::open(ctx.inputs[f], gsr::response::kResponseType);
      const auto r = gsr::response::read_response(in);
      const std::string prep = in.choice("preparation", gsr::kPreparations);
      if (f == 0) {
        preparation = prep;
        direction = r.direction_deg;
        width = r.width;
      } else if (prep != preparation || r.direction_deg != direction) {
        throw gsr::Error::input("responses of different preparations or load directions",
                                {.file = ctx.inputs[f].string(), .key = "preparation, direction_deg",
                                 .value = prep + ", " + gsr::params::format_number(r.direction_deg),
                                 .expected = preparation + ", " + gsr::params::format_number(direction) +
                                             " (those of " + ctx.inputs[0].string() + ")"});
      }
      gsr::analysis::SampleResponses s{.bottom_grains = r.bottom_grains, .force = r.force, .width = r.width};
      for (std::size_t o = 0; o < r.load_points; ++o) {
        ++total;
        if (!r.linear[o] && !all_overloads) {
          ++excluded;
          continue;
        }
        const std::size_t row = o * r.bottom_grains;
        s.offset.insert(s.offset.end(), r.offset_x.begin() + row, r.offset_x.begin() + row + r.bottom_grains);
        s.dfx.insert(s.dfx.end(), r.delta_fx.begin() + row, r.delta_fx.begin() + row + r.bottom_grains);
        s.dfy.insert(s.dfy.end(), r.delta_fy.begin() + row, r.delta_fy.begin() + row + r.bottom_grains);
        ++s.overloads;
      }
      const std::int64_t sample = in.integer("sample");
      const auto seen = std::find(sample_numbers.begin(), sample_numbers.end(), sample);
      if (seen != sample_numbers.end())  // a sample given twice would count twice
        throw gsr::Error::input("two responses of the same sample",
                                {.file = ctx.inputs[f].string(), .key = "sample", .value = std::to_string(sample),
                                 .expected = "one response per sample (also in " +
                                             ctx.inputs[static_cast<std::size_t>(seen - sample_numbers.begin())].string() + ")"});
      samples.push_back(std::move(s));
      sample_numbers.push_back(sample);
      h_sum += r.layer_thickness;
      d_sum += r.mean_diameter;
    }
    const double h = h_sum / static_cast<double>(samples.size());
    const double d_mean = d_sum / static_cast<double>(samples.size());
    const double window = params.window_over_mean_diameter * d_mean;
    // The box repeats every W: beyond |x| = W/2 a profile only repeats itself.
    const double x_max = std::min(params.x_over_h_max * h, 0.5 * width);
    const auto grid = gsr::analysis::symmetric_grid(x_max, params.x_over_h_step * h);
    const auto p = gsr::analysis::coarse_grain(samples, window, grid);
    if (p.overloads == 0)
      throw gsr::Error::input("no overload in the linear regime to average",
                              {.file = ctx.inputs[0].string(), .key = "load_points/linear", .value = "all 0"});

    gsr::artifact::ArtifactWriter out(ctx.output, gsr::artifact::kProfileType,
                                      {.stage = "coarse-grain",
                                       .parameters = gsr::params::canonical_text(gsr::CoarseGrainStageParams{params}),
                                       .inputs = ctx.inputs});
    gsr::analysis::write_profile(out,
                                 {.preparation = preparation, .direction_deg = direction, .layer_thickness = h,
                                  .mean_diameter = d_mean, .window = window, .width = width,
                                  .overloads_excluded = excluded, .overloads_total = total,
                                  .nonlinear_included = all_overloads, .sample_numbers = sample_numbers},
                                 grid, p);
    out.commit();
    char lengths[64];  // for the reader: 4 digits (the artifact has every digit)
    std::snprintf(lengths, sizeof lengths, "h %.4g, l %.4g", h, window);
    ctx.log.info(preparation + " " + gsr::params::format_number(direction) + " deg: " + std::to_string(p.overloads) +
                 " overloads (" + std::to_string(excluded) + " excluded), " + lengths);
  });
}
