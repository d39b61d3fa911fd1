#include "artifact/invariants.hpp"

#include <cmath>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "artifact/reader.hpp"
#include "artifact/types.hpp"
#include "core/error.hpp"
#include "core/params.hpp"

namespace gsr::artifact {
namespace {

enum class Bound {
  finite,       // any finite number
  positive,     // finite, > 0
  nonnegative,  // finite, >= 0
  fraction,     // finite, in (0, 1]
  poisson,      // plane-strain Poisson ratio: finite, in [-1, 0.5]
  poisson_2d,   // 2D Poisson ratio: finite, in [-1, 1]
  angle,        // load direction in degrees: finite, in [-180, 180]
  flag,         // 0 or 1 (integer datasets and attributes)
};

const char* expected_text(Bound b) {
  switch (b) {
    case Bound::finite: return "a finite number";
    case Bound::positive: return "a finite number > 0";
    case Bound::nonnegative: return "a finite number >= 0";
    case Bound::fraction: return "a finite number in (0, 1]";
    case Bound::poisson: return "a Poisson ratio in [-1, 0.5]";
    case Bound::poisson_2d: return "a 2D Poisson ratio in [-1, 1]";
    case Bound::angle: return "an angle in [-180, 180] degrees";
    case Bound::flag: return "0 or 1";
  }
  return "";
}

bool holds(Bound b, double v) {
  switch (b) {
    case Bound::finite: return std::isfinite(v);
    case Bound::positive: return std::isfinite(v) && v > 0.0;
    case Bound::nonnegative: return std::isfinite(v) && v >= 0.0;
    case Bound::fraction: return std::isfinite(v) && v > 0.0 && v <= 1.0;
    case Bound::poisson: return std::isfinite(v) && v >= -1.0 && v <= 0.5;
    case Bound::poisson_2d: return std::isfinite(v) && v >= -1.0 && v <= 1.0;
    case Bound::angle: return std::isfinite(v) && v >= -180.0 && v <= 180.0;
    case Bound::flag: return v == 0.0 || v == 1.0;
  }
  return false;
}

// `name` is a dataset, a root attribute, or a group ("engine/"): every f64 dataset in it.
// `nan_allowed`: NaN means "not available" there (and is printed so), any other value
// must satisfy the bound.
struct Rule {
  std::string_view name;
  Bound bound;
  bool nan_allowed = false;
};

// The engine state and model of deposits and packings (formats/engine_artifact.cpp).
const std::vector<Rule> kEngineRules = {
    {"engine/", Bound::finite},
    {"engine/radius", Bound::positive},
    {"engine/scalars", Bound::positive},  // dt, periodic width, blow-up energy reference
    {"engine/fixed", Bound::flag},
    {"engine/pairs/damping", Bound::nonnegative},
    {"engine/pairs/touching", Bound::flag},
    {"engine/pairs/sliding", Bound::flag},
    {"model/", Bound::finite},
};

// The attributes of the loaded layer that responses and profiles both carry.
const std::vector<Rule> kLayerRules = {
    {"width", Bound::positive},
    {"layer_thickness", Bound::positive},
    {"mean_diameter", Bound::positive},
    {"direction_deg", Bound::angle},
};

std::vector<Rule> joined(const std::vector<Rule>& common, std::vector<Rule> own) {
  own.insert(own.begin(), common.begin(), common.end());
  return own;
}

const std::vector<Rule>& rules_of(const std::string& format) {
  static const std::vector<Rule> none;
  static const std::vector<Rule> deposit = kEngineRules;
  static const std::vector<Rule> packing = joined(kEngineRules, {
      {"microstructure/h", Bound::positive},
      {"microstructure/d_mean", Bound::positive},
      {"microstructure/phi_bulk", Bound::fraction, true},  // NaN: a layer too thin for a bulk slab
      {"microstructure/z_all", Bound::nonnegative},
      {"microstructure/contact_angle_density", Bound::nonnegative},
      {"microstructure/force_angle_density", Bound::nonnegative},
  });
  static const std::vector<Rule> response = joined(kLayerRules, {
      {"force", Bound::positive},
      {"force_over_mean_weight", Bound::positive},
      {"mean_grain_weight", Bound::positive},
      {"linearity_tolerance", Bound::nonnegative},
      {"bottom/", Bound::finite},
      {"response/", Bound::finite},
      {"linearity/", Bound::finite},
      {"figure7/", Bound::finite},
      {"load_points/x", Bound::finite},
      {"load_points/y", Bound::finite},
      {"load_points/linear", Bound::flag},
  });
  static const std::vector<Rule> profile = joined(kLayerRules, {
      {"window", Bound::positive},
      {"profile/", Bound::finite},
      {"samples/", Bound::finite},
      {"profile/h_se_zz", Bound::nonnegative},
      {"profile/h_se_xz", Bound::nonnegative},
      {"profile/se_samples_zz", Bound::nonnegative},
      {"profile/se_samples_xz", Bound::nonnegative},
      {"profile/se_overloads_zz", Bound::nonnegative},
      {"profile/se_overloads_xz", Bound::nonnegative},
  });
  static const std::vector<Rule> fit = {
      {"nu_vertical", Bound::poisson},
      {"nu_joint", Bound::poisson},
      {"nu_2d_vertical", Bound::poisson_2d},
      {"nu_2d_joint", Bound::poisson_2d},
      {"nu_vertical_se_curvature", Bound::nonnegative},
      {"nu_joint_se_curvature", Bound::nonnegative},
      // NaN: the directions' profiles have different samples (no paired bootstrap)
      {"nu_vertical_se_bootstrap", Bound::nonnegative, true},
      {"nu_joint_se_bootstrap", Bound::nonnegative, true},
      {"nu_vertical_bias_bootstrap", Bound::finite, true},
      {"nu_joint_bias_bootstrap", Bound::finite, true},
      {"orthotropic_c11_over_c33_bias_bootstrap", Bound::finite, true},
      {"orthotropic_c13_over_c33_bias_bootstrap", Bound::finite, true},
      {"orthotropic_c55_over_c33_bias_bootstrap", Bound::finite, true},
      {"chi2_vertical", Bound::nonnegative},
      {"chi2_joint", Bound::nonnegative},
      {"chi2_per_dof_vertical", Bound::nonnegative},
      {"chi2_per_dof_joint", Bound::nonnegative},
      {"nu_vertical_at_bound", Bound::flag},
      {"nu_joint_at_bound", Bound::flag},
      {"orthotropic_c11_over_c33", Bound::positive},
      {"orthotropic_c13_over_c33", Bound::finite},
      {"orthotropic_c55_over_c33", Bound::positive},
      {"orthotropic_c11_over_c33_se_bootstrap", Bound::nonnegative, true},
      {"orthotropic_c13_over_c33_se_bootstrap", Bound::nonnegative, true},
      {"orthotropic_c55_over_c33_se_bootstrap", Bound::nonnegative, true},
      {"chi2_orthotropic", Bound::nonnegative},
      {"chi2_per_dof_orthotropic", Bound::nonnegative},
      {"orthotropic_converged", Bound::flag},
      {"curves/", Bound::finite},
      {"scan/", Bound::finite},
      {"peaks/", Bound::finite, true},
  };
  if (format == kDepositType.format) return deposit;
  if (format == kPackingType.format) return packing;
  if (format == kResponseType.format) return response;
  if (format == kProfileType.format) return profile;
  if (format == kFitType.format) return fit;
  return none;
}

void check_value(const ArtifactReader& a, const Rule& r, const std::string& where, double v) {
  if (holds(r.bound, v) || (r.nan_allowed && std::isnan(v))) return;
  throw Error::input("value out of range", {.file = a.path().string(), .key = where, .value = params::format_number(v),
                                            .expected = expected_text(r.bound)});
}

void check_dataset(const ArtifactReader& a, const Rule& r, const std::string& name) {
  const ElementType type = a.info(name).type;
  std::vector<double> values;
  if (type == ElementType::f64) {
    values = a.doubles(name);
  } else if (r.bound == Bound::flag && type == ElementType::u8) {
    for (std::uint8_t v : a.uint8s(name)) values.push_back(v);
  } else {
    return;  // integer counters: their element type is their range
  }
  for (std::size_t k = 0; k < values.size(); ++k)
    check_value(a, r, "dataset '" + name + "' element " + std::to_string(k), values[k]);
}

void check_attribute(const ArtifactReader& a, const Rule& r, const std::string& name, const AttributeValue& value) {
  double v = 0.0;
  if (const double* d = std::get_if<double>(&value)) v = *d;
  else if (const std::int64_t* i = std::get_if<std::int64_t>(&value)) v = static_cast<double>(*i);
  else if (const std::uint64_t* u = std::get_if<std::uint64_t>(&value)) v = static_cast<double>(*u);
  else
    throw Error::input("a text attribute where a number is expected",
                       {.file = a.path().string(), .key = "attribute '" + name + "'", .expected = expected_text(r.bound)});
  check_value(a, r, "attribute '" + name + "'", v);
}

}  // namespace

void check_invariants(const ArtifactReader& a) {
  const auto& rules = rules_of(a.format());
  if (rules.empty()) return;
  const std::vector<std::string> names = a.dataset_names();
  for (const Rule& r : rules) {
    const std::string name(r.name);
    if (name.ends_with('/')) {
      for (const std::string& d : names)
        if (d.starts_with(name) && a.info(d).type == ElementType::f64) check_dataset(a, r, d);
    } else if (a.has(name)) {
      check_dataset(a, r, name);
    } else if (const auto it = a.attributes().find(name); it != a.attributes().end()) {
      check_attribute(a, r, name, it->second);
    }
  }
}

}  // namespace gsr::artifact
