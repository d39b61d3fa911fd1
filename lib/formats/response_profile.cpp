#include "formats/response_profile.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "core/params.hpp"
#include "formats/response_artifact.hpp"
#include "formats/schemas.hpp"

namespace gsr::analysis {

ResponseProfile profile_of_responses(const std::vector<std::filesystem::path>& responses,
                                     const CoarseGrainParams& params, bool all_overloads) {
  ResponseProfile out;
  ProfileHeader& head = out.header;
  head.nonlinear_included = all_overloads;
  std::vector<SampleResponses> samples;
  double h_sum = 0.0, d_sum = 0.0;
  for (std::size_t f = 0; f < responses.size(); ++f) {
    const auto in = formats::open(responses[f], response::kResponseType);
    const auto r = response::read_response(in);
    const std::string prep = in.choice("preparation", kPreparations);
    if (f == 0) {
      head.preparation = prep;
      head.direction_deg = r.direction_deg;
      head.width = r.width;
    } else if (prep != head.preparation || r.direction_deg != head.direction_deg) {
      throw Error::input("responses of different preparations or load directions",
                         {.file = responses[f].string(), .key = "preparation, direction_deg",
                          .value = prep + ", " + params::format_number(r.direction_deg),
                          .expected = head.preparation + ", " + params::format_number(head.direction_deg) + " (those of " +
                                      responses[0].string() + ")"});
    }
    SampleResponses s{.bottom_grains = r.bottom_grains, .force = r.force, .width = r.width};
    for (std::size_t o = 0; o < r.load_points; ++o) {
      ++head.overloads_total;
      if (!r.linear[o] && !all_overloads) {
        ++head.overloads_excluded;
        continue;
      }
      const std::size_t row = o * r.bottom_grains;
      s.offset.insert(s.offset.end(), r.offset_x.begin() + row, r.offset_x.begin() + row + r.bottom_grains);
      s.dfx.insert(s.dfx.end(), r.delta_fx.begin() + row, r.delta_fx.begin() + row + r.bottom_grains);
      s.dfy.insert(s.dfy.end(), r.delta_fy.begin() + row, r.delta_fy.begin() + row + r.bottom_grains);
      ++s.overloads;
    }
    const std::int64_t sample = in.integer("sample");
    const auto& seen_numbers = head.sample_numbers;
    const auto seen = std::find(seen_numbers.begin(), seen_numbers.end(), sample);
    if (seen != seen_numbers.end())  // a sample given twice would count twice
      throw Error::input("two responses of the same sample",
                         {.file = responses[f].string(), .key = "sample", .value = std::to_string(sample),
                          .expected = "one response per sample (also in " +
                                      responses[static_cast<std::size_t>(seen - seen_numbers.begin())].string() + ")"});
    samples.push_back(std::move(s));
    head.sample_numbers.push_back(sample);
    h_sum += r.layer_thickness;
    d_sum += r.mean_diameter;
  }
  head.layer_thickness = h_sum / static_cast<double>(samples.size());
  head.mean_diameter = d_sum / static_cast<double>(samples.size());
  head.window = params.window_over_mean_diameter * head.mean_diameter;
  // The box repeats every W: beyond |x| = W/2 a profile only repeats itself.
  const double x_max = std::min(params.x_over_h_max * head.layer_thickness, 0.5 * head.width);
  out.grid = symmetric_grid(x_max, params.x_over_h_step * head.layer_thickness);
  out.profile = coarse_grain(samples, head.window, out.grid);
  if (out.profile.overloads == 0)
    throw Error::input("no overload in the linear regime to average",
                       {.file = responses[0].string(), .key = "load_points/linear", .value = "all 0"});
  return out;
}

}  // namespace gsr::analysis
