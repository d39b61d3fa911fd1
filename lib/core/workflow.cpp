#include "core/workflow.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"

namespace gsr {

void check_overload(const OverloadParams& o, const std::string& file) {
  const std::string per_sample = std::to_string(o.load_points_per_sample);
  if (o.figure7_load_point >= o.load_points_per_sample)
    throw Error::input("load point index out of range",
                       {.file = file, .key = "overload.figure7_load_point",
                        .value = std::to_string(o.figure7_load_point),
                        .expected = "less than overload.load_points_per_sample = " + per_sample});
  if (o.dynamic_audit && o.method == "dynamic")
    throw Error::input("a dynamic audit needs a static method",
                       {.file = file, .key = "overload.dynamic_audit", .value = "method " + o.method,
                        .expected = "overload.method: static or static-sliding (the dynamic method audits itself)"});
  if (o.dynamic_audit && o.dynamic_audit->load_points > o.load_points_per_sample)
    throw Error::input("more audited load points than load points",
                       {.file = file, .key = "overload.dynamic_audit.load_points",
                        .value = std::to_string(o.dynamic_audit->load_points),
                        .expected = "at most overload.load_points_per_sample = " + per_sample});
}

namespace {

// Sets the key path of `text` ("section.key=value") in the workflow's YAML tree.
void apply_override(YAML::Node root, const std::string& text) {
  const auto refuse = [&](const std::string& message, const std::string& expected) {
    return Error::input(message, {.file = "--set", .value = text, .expected = expected});
  };
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw refuse("not a key=value override", "section.key=value, e.g. contact.mu=0.4");
  std::vector<std::string> keys;
  for (std::size_t start = 0;;) {
    const std::size_t dot = text.find('.', start);
    const std::size_t end = std::min(dot, eq);
    keys.push_back(text.substr(start, end - start));
    if (keys.back().empty()) throw refuse("an empty key in the override", "section.key=value, e.g. contact.mu=0.4");
    if (dot >= eq) break;
    start = dot + 1;
  }
  YAML::Node value;
  try {
    value = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::Exception&) {
    throw refuse("malformed value in the override", "a YAML value: a number, a word or a list like [0,45]");
  }
  YAML::Node node = root;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    YAML::Node child = node[keys[i]];
    if (child.IsDefined() && !child.IsNull() && !child.IsMap())
      throw refuse("the override goes into a key that is not a section", text.substr(0, eq) + " with a section there");
    if (!child.IsMap()) node[keys[i]] = YAML::Node(YAML::NodeType::Map);
    node.reset(node[keys[i]]);  // reset: rebinds (assignment would copy the value)
  }
  node[keys.back()] = value;
}

Workflow read_workflow(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  if (overrides.empty()) return params::from_yaml_file<Workflow>(file);
  YAML::Node root = params::load_yaml_file(file);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  for (const std::string& o : overrides) apply_override(root, o);
  return params::from_yaml<Workflow>(root, file.string());
}

Workflow checked_workflow(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  Workflow w = read_workflow(file, overrides);
  const std::string name = file.string();
  w.file = file.generic_string();
  if (w.grain_by_grain.placement == "drop") w.grain_by_grain.placement.clear();  // the default, written as absent
  if (w.contact.tangential_spring == "rectangle") w.contact.tangential_spring.clear();  // likewise
  if (w.contact.normal_law == "linear") w.contact.normal_law.clear();  // likewise
  if (w.contact.tangential_law == "linear") w.contact.tangential_law.clear();  // likewise
  if (w.elastic_fit.nu_min >= w.elastic_fit.nu_max)
    throw Error::input("empty fit interval", {.file = name, .key = "elastic_fit.nu_min",
                                              .value = params::format_number(w.elastic_fit.nu_min),
                                              .expected = "less than elastic_fit.nu_max = " +
                                                          params::format_number(w.elastic_fit.nu_max)});
  check_overload(w.overload, name);
  if (w.overload.dynamic_audit)
    for (std::size_t i = 0; i < w.overload.dynamic_audit->directions_deg.size(); ++i) {
      const double d = w.overload.dynamic_audit->directions_deg[i];
      if (std::find(w.load_directions_deg.begin(), w.load_directions_deg.end(), d) == w.load_directions_deg.end())
        throw Error::input("an audited direction that is not a load direction",
                           {.file = name, .key = "overload.dynamic_audit.directions_deg[" + std::to_string(i) + "]",
                            .value = params::format_number(d), .expected = "one of load_directions_deg"});
    }
  // Two directions the tables and the report could not tell apart are refused here, not
  // after the whole run: the same file tag, the same label as the report prints it (%g),
  // or closer than a thousandth of a degree.
  const auto label = [](double d) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", d);
    return std::string(text);
  };
  const auto check_distinct = [&](const std::vector<double>& list, const std::string& key) {
    for (std::size_t i = 0; i < list.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (list[i] == list[j] || direction_tag(list[i]) == direction_tag(list[j]) ||  // -0 == 0
            label(list[i]) == label(list[j]) || std::abs(list[i] - list[j]) < kMinDirectionSeparationDeg)
          throw Error::input("duplicate load direction",
                             {.file = name, .key = key + "[" + std::to_string(i) + "]",
                              .value = params::format_number(list[i]) + " (against " + key + "[" + std::to_string(j) +
                                       "] = " + params::format_number(list[j]) + ")",
                              .expected = "distinct directions, at least " +
                                          params::format_number(kMinDirectionSeparationDeg) + " degree apart"});
  };
  check_distinct(w.load_directions_deg, "load_directions_deg");
  check_distinct(w.sweep_directions_deg, "sweep_directions_deg");
  // The sweep runs the load directions too: a sweep direction is one of them or apart from all.
  for (std::size_t i = 0; i < w.sweep_directions_deg.size(); ++i)
    for (std::size_t j = 0; j < w.load_directions_deg.size(); ++j) {
      const double s = w.sweep_directions_deg[i], l = w.load_directions_deg[j];
      if (direction_tag(s) != direction_tag(l) && (label(s) == label(l) || std::abs(s - l) < kMinDirectionSeparationDeg))
        throw Error::input("a sweep direction too close to a load direction",
                           {.file = name, .key = "sweep_directions_deg[" + std::to_string(i) + "]",
                            .value = params::format_number(s) + " (against load_directions_deg[" + std::to_string(j) +
                                     "] = " + params::format_number(l) + ")",
                            .expected = "the same direction, or at least " +
                                        params::format_number(kMinDirectionSeparationDeg) + " degree apart"});
    }
  return w;
}

}  // namespace

Workflow load_workflow(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  try {
    return checked_workflow(file, overrides);
  } catch (const Error& e) {
    // An error about an overridden key (or one inside it) is the override's.
    const std::string& key = e.context().key;
    for (const std::string& o : overrides) {
      const std::string path = o.substr(0, o.find('='));
      if (e.context().file != "--set" &&
          (key == path || key.starts_with(path + ".") || key.starts_with(path + "[")))
        throw Error::input(e.message(), {.file = "--set " + o, .key = key, .value = e.context().value,
                                         .expected = e.context().expected});
    }
    throw;
  }
}

namespace {

// The overload's dynamic relaxations (the dynamic method and its audit) are the dynamic
// path itself: the static finish of equilibrate is not theirs.
EquilibriumParams dynamic_only(EquilibriumParams e) {
  e.static_finish.reset();
  return e;
}

}  // namespace

std::vector<StageParamFile> stage_param_files(const Workflow& w, const std::string& run) {
  std::vector<StageParamFile> files;
  for (const std::string& prep : w.preparations) {
    PrepareParams p{.seed = w.seed, .preparation = prep, .grains = w.grains, .box = w.box,
                    .contact = w.contact, .integrator = w.integrator};
    if (prep == "rain-like") p.rain_like = w.rain_like;
    if (prep == "grain-by-grain") p.grain_by_grain = w.grain_by_grain;
    files.push_back({"prepare-" + prep, params::canonical_text(p)});
  }
  files.push_back({"equilibrate", params::canonical_text(EquilibrateParams{.equilibrium = w.equilibrium})});
  const auto overload_file = [&](double direction, const OverloadParams& overload) {
    files.push_back({"overload-" + direction_tag(direction),
                     params::canonical_text(OverloadStageParams{.seed = w.seed,
                                                                .direction_deg = direction,
                                                                .equilibrium = dynamic_only(w.equilibrium),
                                                                .overload = overload})});
  };
  for (double direction : w.load_directions_deg) {
    OverloadParams overload = w.overload;
    if (overload.dynamic_audit) {  // audited here, or not at all (dynamic_audit.directions_deg)
      const auto& audited = overload.dynamic_audit->directions_deg;
      if (!audited.empty() && std::find(audited.begin(), audited.end(), direction) == audited.end())
        overload.dynamic_audit.reset();
      else
        overload.dynamic_audit->directions_deg.clear();
    }
    overload_file(direction, overload);
  }
  // The sweep's other directions: the workflow's method, no dynamic audit (the load
  // directions' audits cross-check the method).
  for (double direction : sweep_directions(w)) {
    if (std::any_of(w.load_directions_deg.begin(), w.load_directions_deg.end(),
                    [&](double d) { return direction_tag(d) == direction_tag(direction); }))
      continue;
    OverloadParams overload = w.overload;
    overload.dynamic_audit.reset();
    overload_file(direction, overload);
  }
  files.push_back({"coarse-grain",
                   params::canonical_text(CoarseGrainStageParams{.coarse_grain = w.coarse_grain})});
  files.push_back({"elastic-fit", params::canonical_text(ElasticFitStageParams{
                                      .seed = w.seed, .elastic_fit = w.elastic_fit})});
  files.push_back({"report", params::canonical_text(ReportStageParams{
                                 .workflow = w.name, .workflow_file = w.file, .run = run, .preparations = w.preparations,
                                 .load_directions_deg = w.load_directions_deg})});
  return files;
}

std::vector<double> sweep_directions(const Workflow& w) {
  std::vector<double> all;
  for (const auto* list : {&w.load_directions_deg, &w.sweep_directions_deg})
    for (double d : *list)
      if (std::none_of(all.begin(), all.end(), [&](double a) { return direction_tag(a) == direction_tag(d); }))
        all.push_back(d);
  std::sort(all.begin(), all.end());
  return all;
}

std::string sample_tag(std::int64_t sample) {
  std::string digits = std::to_string(sample);
  if (digits.size() < 2) digits.insert(0, 2 - digits.size(), '0');
  return "s" + digits;
}

std::string direction_tag(double degrees) {
  std::string text = params::format_number(degrees);
  std::replace(text.begin(), text.end(), '-', 'm');  // "-45" -> "m45deg": safe in file names
  return text + "deg";
}

}  // namespace gsr
