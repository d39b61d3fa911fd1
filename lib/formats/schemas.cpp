#include "formats/schemas.hpp"

#include <algorithm>
#include <numeric>
#include <string>

#include "artifact/reader.hpp"
#include "artifact/types.hpp"
#include "core/error.hpp"
#include "core/params.hpp"

namespace gsr::formats {
namespace {

using artifact::AttributeRule;
using artifact::AttributeType;
using artifact::Bound;
using artifact::DatasetRule;
using artifact::Schema;
using artifact::fixed;
using artifact::sized;
using E = artifact::ElementType;

template <class T>
std::vector<T> joined(std::vector<T> a, const std::vector<T>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// What ArtifactWriter stamps on every artifact.
const std::vector<AttributeRule> kProvenance = {
    {"format", AttributeType::text},           {"format_version", AttributeType::i64, Bound::any},
    {"stage", AttributeType::text},            {"program_version", AttributeType::text},
    {"parameters", AttributeType::text},       {"parameters_sha256", AttributeType::text},
    {"seed", AttributeType::u64, Bound::any},  {"input_sha256sums", AttributeType::text},
    {"content_sha256", AttributeType::text},
};

// The engine state of deposits, packings and checkpoints (formats/engine_artifact.cpp):
// `grains` discs, `pairs` candidate pairs, `history` Gear derivatives per coordinate.
const std::vector<DatasetRule> kEngineState = {
    {"engine/counters", E::u64, {fixed(6)}, Bound::any},
    {"engine/scalars", E::f64, {fixed(3)}, Bound::positive},  // dt, periodic width, blow-up energy reference
    {"engine/scheme", E::u8, {fixed(1)}, Bound::flag},
    {"engine/radius", E::f64, {sized("grains")}, Bound::positive},
    {"engine/fixed", E::u8, {sized("grains")}, Bound::flag},
    {"engine/{x|y|theta}", E::f64, {sized("history"), sized("grains")}},
    {"engine/{force_x|force_y|torque|external_fx|external_fy|x_ref|y_ref}", E::f64, {sized("grains")}},
    {"engine/pairs/{i|j}", E::u64, {sized("pairs")}, Bound::any, false, true, false, "grains"},
    {"engine/pairs/{shift|xi}", E::f64, {sized("pairs")}},
    {"engine/pairs/damping", E::f64, {sized("pairs")}, Bound::nonnegative},
    {"engine/pairs/vt_previous", E::f64, {sized("pairs")}, Bound::finite, false, false},
    {"engine/pairs/{touching|sliding}", E::u8, {sized("pairs")}, Bound::flag},
};

// The model beside the state in deposits and packings.
const std::vector<DatasetRule> kEngine = joined(kEngineState, {
    // The ranges EngineParams::validate() and the plan enforce, so that the refusal names the dataset.
    {"model/{density|dt|k_n|skin}", E::f64, {fixed(1)}, Bound::positive},
    {"model/{gamma_n|gravity|k_t|mu}", E::f64, {fixed(1)}, Bound::nonnegative},
    {"model/damping_ratio", E::f64, {fixed(1)}, Bound::damping_ratio},
    {"model/switches", E::u8, {sized("model_switches")}, Bound::any},
});

// Every disc lies within a period of the cell: the engine wraps x into [0, width) at each
// neighbour-list build and a disc drifts less than the skin between two builds. (A disc far
// outside would be wrapped with its digits lost, onto another.)
void discs_within_a_period(const artifact::ArtifactReader& a) {
  const double width = a.doubles("engine/scalars")[1];
  const std::vector<double> x = a.doubles("engine/x");  // history x grains: row 0 the positions
  const std::size_t n = a.doubles("engine/radius").size();
  for (std::size_t i = 0; i < n && i < x.size(); ++i)
    if (!(x[i] >= -width && x[i] < 2.0 * width))
      throw Error::input("a disc more than a period outside the cell",
                         {.file = a.path().string(), .key = "dataset 'engine/x' element " + std::to_string(i),
                          .value = params::format_number(x[i]),
                          .expected = "-width <= x < 2 width, width = " + params::format_number(width) +
                                      " (dataset 'engine/scalars' element 1)"});
}

// What dem::Engine refuses when it restores a state, said here with the file and datasets:
// the model's time step is the state's, and the periodic width holds two of the largest
// discs and the skin (the minimum image is unique).
void engine_relations(const artifact::ArtifactReader& a) {
  discs_within_a_period(a);
  const double dt = a.doubles("model/dt")[0], state_dt = a.doubles("engine/scalars")[0];
  if (dt != state_dt)
    throw Error::input("a model time step other than the state's",
                       {.file = a.path().string(), .key = "dataset 'model/dt'", .value = params::format_number(dt),
                        .expected = params::format_number(state_dt) + " (dataset 'engine/scalars' element 0)"});
  double r_max = 0.0;
  for (double r : a.doubles("engine/radius")) r_max = std::max(r_max, r);
  const double width = a.doubles("engine/scalars")[1], skin = a.doubles("model/skin")[0];
  if (!(width > 2.0 * (2.0 * r_max + skin)))
    throw Error::input("a periodic width too small for the largest discs and the skin",
                       {.file = a.path().string(), .key = "dataset 'model/skin'", .value = params::format_number(skin),
                        .expected = "below width / 2 - 2 R_max = " + params::format_number(width / 2.0 - 2.0 * r_max) +
                                    " (dataset 'engine/scalars' element 1, 'engine/radius')"});
}

// The parts of the model's contact law other than the default, by name (formats/engine_artifact.cpp).
const std::vector<AttributeRule> kModelParts = {
    {"model.{tangential_spring|normal_law|tangential_law}", AttributeType::text, Bound::any, false, false},
};

const std::vector<AttributeRule> kSampleAttributes = {
    {"preparation", AttributeType::text},
    {"sample", AttributeType::i64, Bound::count},
};

const Schema kDeposit{
    .format = "gsr.deposit",
    .datasets = kEngine,
    .attributes = joined(joined(joined(kProvenance, kSampleAttributes), kModelParts),
                         {{"deposition_steps", AttributeType::u64, Bound::any}}),
    .relations = engine_relations,
};

const Schema kPacking{
    .format = "gsr.packing",
    .datasets = joined(kEngine,
                       {
                           {"microstructure/angle_bin_centers", E::f64, {sized("angle_bins")}, Bound::finite, false, true, true},
                           {"microstructure/{contact_angle_density|force_angle_density|force_angle_density_weighted}",
                            E::f64, {sized("angle_bins")}, Bound::nonnegative},
                           {"microstructure/contact_counts", E::u64, {fixed(5)}, Bound::any},
                           {"microstructure/fabric", E::f64, {fixed(8)}},
                           {"microstructure/{h|d_mean}", E::f64, {fixed(1)}, Bound::positive},
                           // NaN: a layer too thin for a bulk slab
                           {"microstructure/phi_bulk", E::f64, {fixed(1)}, Bound::fraction, true},
                           {"microstructure/{z_all|z_bulk_all|z_nonrattler}", E::f64, {fixed(1)}, Bound::nonnegative, true},
                           {"microstructure/{bulk_hi|bulk_lo|h_equiv|y_bottom|y_top}", E::f64, {fixed(1)}, Bound::finite, true},
                       }),
    .attributes = joined(joined(joined(kProvenance, kSampleAttributes), kModelParts),
                         {
                             {"deposition_steps", AttributeType::u64, Bound::any},
                             {"relaxation_steps", AttributeType::u64, Bound::any},
                             {"steps_to_equilibrium", AttributeType::u64, Bound::any, false, false},
                         }),
    .relations = engine_relations,
};

// A grain-by-grain deposition's checkpoint (formats/deposition_checkpoint.hpp): the pile's
// state; with held grains (grain_by_grain.hold) their flags and loads.
const Schema kDepositionCheckpoint{
    .format = "gsr.deposition-checkpoint",
    .datasets = joined(kEngineState,
                       {
                           {"deposition/positions", E::u64, {fixed(4)}, Bound::any},
                           {"held/flags", E::u8, {sized("grains")}, Bound::flag, false, false},
                           {"held/{force_x|force_y|torque_over_radius}", E::f64, {sized("grains")}, Bound::finite, false,
                            false},
                       }),
    .attributes = joined(joined(kProvenance, kSampleAttributes),
                         {
                             {"placed", AttributeType::i64, Bound::count},
                             {"disc_steps", AttributeType::u64, Bound::any},
                             {"releases", AttributeType::u64, Bound::any},
                             {"wakes", AttributeType::u64, Bound::any},
                         }),
    .relations = [](const artifact::ArtifactReader& a) {
      discs_within_a_period(a);
      const bool flags = a.has("held/flags");
      for (const char* name : {"held/force_x", "held/force_y", "held/torque_over_radius"})
        if (a.has(name) != flags)
          throw Error::input("held grains' flags and loads that do not come together",
                             {.file = a.path().string(), .key = std::string("dataset '") + name + "'",
                              .expected = "present exactly when dataset 'held/flags' is"});
      // Every grain placed is a mobile disc of the pile; the bottom line's are fixed, never held.
      const std::vector<std::uint8_t> fixed = a.uint8s("engine/fixed");
      const auto mobile = static_cast<std::int64_t>(std::count(fixed.begin(), fixed.end(), std::uint8_t{0}));
      if (a.integer("placed") != mobile)
        throw Error::input("a count of grains placed other than the pile's mobile discs",
                           {.file = a.path().string(), .key = "attribute 'placed'",
                            .value = std::to_string(a.integer("placed")),
                            .expected = std::to_string(mobile) + " (the zeros of dataset 'engine/fixed')"});
      if (!flags) return;
      const std::vector<std::uint8_t> held = a.uint8s("held/flags");
      for (std::size_t g = 0; g < held.size() && g < fixed.size(); ++g)
        if (held[g] && fixed[g])
          throw Error::input("a bottom disc held", {.file = a.path().string(),
                                                    .key = "dataset 'held/flags' element " + std::to_string(g),
                                                    .value = "1", .expected = "0 (a fixed disc in dataset 'engine/fixed')"});
    },
};

// A relaxation's checkpoint (formats/relaxation_checkpoint.hpp): the engine state and the
// relaxation's counters, for the deposit of that content.
const Schema kRelaxationCheckpoint{
    .format = "gsr.relaxation-checkpoint",
    .datasets = kEngineState,
    .attributes = joined(kProvenance,
                         {
                             {"deposit_content_sha256", AttributeType::text},
                             {"relaxation_steps", AttributeType::u64, Bound::any},
                             {"checks", AttributeType::u64, Bound::any},
                             {"finish_attempts", AttributeType::u64, Bound::any},
                             {"last_finish_attempt", AttributeType::u64, Bound::any},
                             {"trial_steps", AttributeType::u64, Bound::any},
                         }),
    .relations = discs_within_a_period,
};

// The loaded layer that responses and profiles both describe.
const std::vector<AttributeRule> kLayer = {
    {"preparation", AttributeType::text},
    {"width", AttributeType::f64, Bound::positive},
    {"layer_thickness", AttributeType::f64, Bound::positive},
    {"mean_diameter", AttributeType::f64, Bound::positive},
    {"direction_deg", AttributeType::f64, Bound::angle},
};

// One sample's overloads: `points` load points, `bottom` bottom grains, `contacts` the
// contact forces of figure 7, `audited` load points run again by the dynamic method.
const Schema kResponse{
    .format = "gsr.response",
    .datasets =
        {
            {"bottom/{before_fx|before_fy|x|y}", E::f64, {sized("bottom")}},
            {"bottom/disc", E::u64, {sized("bottom")}, Bound::any},
            {"linearity/{half_delta_fx|half_delta_fy}", E::f64, {sized("bottom")}},
            {"figure7/{f_n_after|f_n_before|f_t_after|f_t_before|x_i|x_j|y_i|y_j}", E::f64, {sized("contacts")}},
            {"figure7/{i|j}", E::u64, {sized("contacts")}, Bound::any},
            {"load_points/{x|y|force_x|force_y|largest_changed_force|polish_residual}", E::f64, {sized("points")}},
            {"load_points/linear", E::u8, {sized("points")}, Bound::flag},
            {"load_points/{contacts_broken|contacts_made|disc|network_gained|network_lost|polish_at_coulomb|"
             "polish_iterations|polish_new_overlaps|polish_opened|ramp_steps|relaxation_steps|"
             "sliding_contact_steps|sliding_contacts}",
             E::u64, {sized("points")}, Bound::any},
            {"response/{after_fx|after_fy|delta_fx|delta_fy|offset_x}", E::f64, {sized("points"), sized("bottom")}},
            {"response/{sum_delta_fx|sum_delta_fy}", E::f64, {sized("points")}},
            {"dynamic_audit/load_point", E::u64, {sized("audited")}, Bound::any, false, false, false, "points"},
            {"dynamic_audit/linear", E::u8, {sized("audited")}, Bound::flag, false, false},
            {"dynamic_audit/relative_difference", E::f64, {sized("audited")}, Bound::nonnegative, true, false},
            {"dynamic_audit/{contacts_broken|contacts_made|relaxation_steps|sliding_contacts}", E::u64,
             {sized("audited")}, Bound::any, false, false},
        },
    .attributes = joined(joined(kProvenance, kLayer),
                         {
                             {"sample", AttributeType::i64, Bound::count},
                             {"method", AttributeType::text},
                             {"force", AttributeType::f64, Bound::positive},
                             {"force_over_mean_weight", AttributeType::f64, Bound::positive},
                             {"mean_grain_weight", AttributeType::f64, Bound::positive},
                             {"load_point_count", AttributeType::u64, Bound::count, false, true, "points"},
                             {"nonlinear_count", AttributeType::u64, Bound::any},
                             {"figure7_load_point", AttributeType::u64, Bound::any, false, true, {}, "points"},
                             {"linearity_load_point", AttributeType::u64, Bound::any, false, true, {}, "points"},
                             {"linearity_half_linear", AttributeType::i64, Bound::flag},
                             {"linearity_holds", AttributeType::i64, Bound::flag},
                             {"linearity_relative_difference", AttributeType::f64, Bound::nonnegative, true},
                             {"linearity_tolerance", AttributeType::f64, Bound::nonnegative},
                             {"reference_at_coulomb", AttributeType::u64, Bound::any},
                             {"reference_polish_iterations", AttributeType::u64, Bound::any},
                             {"reference_polish_residual", AttributeType::f64, Bound::nonnegative, true},
                         }),
    .relations = [](const artifact::ArtifactReader& a) {
      if (a.unsigned_integer("nonlinear_count") > a.unsigned_integer("load_point_count"))
        throw Error::input("more nonlinear overloads than load points",
                           {.file = a.path().string(), .key = "attribute 'nonlinear_count'",
                            .value = std::to_string(a.unsigned_integer("nonlinear_count")),
                            .expected = "at most load_point_count (" +
                                        std::to_string(a.unsigned_integer("load_point_count")) + ")"});
    },
};

// The mean bottom stresses: `grid` points of x, `samples` rows of per-sample means.
const Schema kProfile{
    .format = "gsr.profile",
    .datasets =
        {
            {"profile/x", E::f64, {sized("grid")}, Bound::finite, false, true, true},
            {"profile/{x_over_h|sigma_zz|sigma_xz|h_sigma_zz|h_sigma_xz}", E::f64, {sized("grid")}},
            {"profile/{se_samples_zz|se_samples_xz|se_overloads_zz|se_overloads_xz|h_se_zz|h_se_xz}", E::f64,
             {sized("grid")}, Bound::nonnegative},
            {"samples/{sigma_zz|sigma_xz}", E::f64, {sized("samples"), sized("grid")}},
            {"samples/overloads", E::u64, {sized("samples")}, Bound::count},
            {"samples/sample", E::i64, {sized("samples")}, Bound::count},
        },
    .attributes = joined(joined(kProvenance, kLayer),
                         {
                             {"window", AttributeType::f64, Bound::positive},
                             {"samples", AttributeType::u64, Bound::count, false, true, "samples"},
                             {"overloads", AttributeType::u64, Bound::count},
                             {"overloads_excluded", AttributeType::u64, Bound::any},
                             {"overloads_total", AttributeType::u64, Bound::count},
                             {"nonlinear_included", AttributeType::i64, Bound::flag},
                         }),
    .relations = [](const artifact::ArtifactReader& a) {
      std::uint64_t sum = 0;
      bool overflow = false;
      for (std::uint64_t c : a.uint64s("samples/overloads")) overflow = overflow || __builtin_add_overflow(sum, c, &sum);
      const std::uint64_t overloads = a.unsigned_integer("overloads"), total = a.unsigned_integer("overloads_total");
      if (overflow || sum != overloads || overloads > total || a.unsigned_integer("overloads_excluded") > total)
        throw Error::input("overload counts that do not add up",
                           {.file = a.path().string(), .key = "attribute 'overloads'", .value = std::to_string(overloads),
                            .expected = "the sum of dataset 'samples/overloads' (" + std::to_string(sum) +
                                        "), at most overloads_total (" + std::to_string(total) +
                                        "), and overloads_excluded at most overloads_total"});
    },
};

// The elasticity fits: curves on `curve_points` points, the nu scan on `scan` points,
// four peak numbers per estimator and direction with `draws` bootstrap replicates each.
const Schema kFit{
    .format = "gsr.fit",
    .datasets =
        {
            // Required: in every direction's group that the file has (a curve comes whole).
            {"curves/{vertical|joint|orthotropic}/{dir}/x_over_h", E::f64, {sized("curve_points")}, Bound::finite, false,
             true, true},
            {"curves/{vertical|joint|orthotropic}/{dir}/{h_sigma_zz|h_sigma_xz}", E::f64, {sized("curve_points")}},
            {"scan/{vertical|joint}/nu", E::f64, {sized("scan")}, Bound::poisson},
            {"scan/{vertical|joint}/chi2", E::f64, {sized("scan")}, Bound::nonnegative},
            {"peaks/{raw|orthotropic}/{dir}/{value|bias}", E::f64, {fixed(4)}, Bound::finite, true},
            {"peaks/{raw|orthotropic}/{dir}/se", E::f64, {fixed(4)}, Bound::nonnegative, true},
            {"peaks/{raw|orthotropic}/{dir}/replicates", E::f64, {sized("draws", 4)}, Bound::finite, true},
        },
    .attributes = joined(kProvenance,
                         {
                             {"preparation", AttributeType::text},
                             {"nu_{vertical|joint}", AttributeType::f64, Bound::poisson, false, true},
                             {"nu_2d_{vertical|joint}", AttributeType::f64, Bound::poisson_2d, false, true},
                             {"nu_{vertical|joint}_se_curvature", AttributeType::f64, Bound::nonnegative, false, true},
                             // NaN: the directions' profiles have different samples (no paired bootstrap)
                             {"nu_{vertical|joint}_se_bootstrap", AttributeType::f64, Bound::nonnegative, true, true},
                             {"nu_{vertical|joint}_bias_bootstrap", AttributeType::f64, Bound::finite, true, true},
                             {"nu_{vertical|joint}_at_bound", AttributeType::i64, Bound::flag, false, true},
                             {"chi2_{vertical|joint|orthotropic}", AttributeType::f64, Bound::nonnegative, false, true},
                             {"chi2_per_dof_{vertical|joint|orthotropic}", AttributeType::f64, Bound::nonnegative, false,
                              true},
                             {"points_{vertical|joint|orthotropic}", AttributeType::u64, Bound::any, false, true},
                             {"orthotropic_{c11_over_c33|c55_over_c33}", AttributeType::f64, Bound::positive, false, true},
                             {"orthotropic_c13_over_c33", AttributeType::f64, Bound::finite, false, true},
                             {"orthotropic_{c11_over_c33|c13_over_c33|c55_over_c33}_se_bootstrap", AttributeType::f64,
                              Bound::nonnegative, true, true},
                             {"orthotropic_{c11_over_c33|c13_over_c33|c55_over_c33}_bias_bootstrap", AttributeType::f64,
                              Bound::finite, true, true},
                             {"orthotropic_converged", AttributeType::i64, Bound::flag, false, true},
                             {"errors_{dir}", AttributeType::text, Bound::any, false, false},
                             {"error_method", AttributeType::text, Bound::any, false, true},
                             {"error_samples", AttributeType::u64, Bound::any, false, true},
                         }),
};

// The stiffness measured on one packing's contact network (formats/stiffness_artifact.hpp):
// the whole layer and its halves (bands = 0), or `bands` height bands.
const Schema kStiffness{
    .format = "gsr.stiffness",
    .datasets =
        {
            {"layer/pressure", E::f64, {fixed(1)}, Bound::positive},
            // NaN: a part too thin for the clamps, not measured
            {"parts/constants", E::f64, {fixed(3), fixed(5)}, Bound::finite, true, false},
            {"parts/counts", E::u64, {fixed(3), fixed(5)}, Bound::any, false, false},
            {"parts/converged", E::u8, {fixed(3)}, Bound::flag, false, false},
            {"bands/constants", E::f64, {sized("bands"), fixed(5)}, Bound::finite, false, false},
            {"bands/{y_lo|y_hi}", E::f64, {sized("bands")}, Bound::finite, false, false},
            {"bands/zz_strain", E::f64, {sized("bands")}, Bound::finite, false, false},
            {"bands/{grains|contacts}", E::u64, {sized("bands")}, Bound::any, false, false},
            {"bands/frame", E::f64, {fixed(2)}, Bound::finite, false, false},
            {"bands/status", E::u64, {fixed(3)}, Bound::any, false, false},
        },
    .attributes = joined(joined(kProvenance, kSampleAttributes),
                         {
                             {"bands", AttributeType::i64, Bound::nonnegative, false, true, "bands"},
                             {"strain", AttributeType::f64, Bound::positive},
                             {"{clamp_over_d|margin_over_d}", AttributeType::f64, Bound::nonnegative},
                             {"not_measured_{whole|lower_half|upper_half}", AttributeType::text, Bound::any, false, false},
                         }),
};

}  // namespace

const artifact::Schema* schema_of(std::string_view format) {
  for (const Schema* s : {&kDeposit, &kPacking, &kResponse, &kProfile, &kFit, &kStiffness, &kDepositionCheckpoint,
                            &kRelaxationCheckpoint})
    if (s->format == format) return s;
  return nullptr;
}

artifact::ArtifactReader open(const std::filesystem::path& path, const artifact::ArtifactType& kind) {
  artifact::ArtifactReader reader = artifact::ArtifactReader::open(path, kind);
  check(reader);
  return reader;
}

artifact::ArtifactReader open_any(const std::filesystem::path& path, UnknownFormat unknown) {
  artifact::ArtifactReader reader = artifact::ArtifactReader::open_any(path);
  if (unknown == UnknownFormat::checksums_only && !schema_of(reader.format())) return reader;
  check(reader);
  return reader;
}

void check(const artifact::ArtifactReader& reader) {
  const Schema* schema = schema_of(reader.format());
  if (!schema)
    throw Error::input("an artifact format without a schema",
                       {.file = reader.path().string(), .key = "attribute 'format'", .value = "'" + reader.format() + "'",
                        .expected = "gsr.deposit, gsr.packing, gsr.response, gsr.profile, gsr.fit or gsr.stiffness"});
  artifact::check_schema(reader, *schema);
}

}  // namespace gsr::formats
