#include "formats/engine_artifact.hpp"

#include <algorithm>
#include <cstring>
#include <type_traits>

#include "core/error.hpp"

namespace gsr::dem {
namespace {


// A Derivatives triple (q0..q3) as one [4, n] dataset.
void write_derivatives(artifact::ArtifactWriter& out, const std::string& name, const Derivatives& d,
                       const std::string& units, const std::string& what) {
  const std::size_t n = d[0].size();
  std::vector<double> flat;
  flat.reserve(4 * n);
  for (const auto& order : d) flat.insert(flat.end(), order.begin(), order.end());
  out.write<double>(name, std::span<const double>(flat), {4, n}, units,
                    what + ": scaled derivatives q_k = dt^k/k! d^k/dt^k, k = 0..3 (rows)");
}

Derivatives read_derivatives(const artifact::ArtifactReader& in, const std::string& name, std::size_t n) {
  const std::vector<double> flat = in.doubles(name);
  if (flat.size() != 4 * n)
    throw Error::input("wrong size", {.file = in.path().string(), .key = "dataset '" + name + "'",
                                      .value = std::to_string(flat.size()),
                                      .expected = std::to_string(4 * n) + " values (4 x discs)"});
  Derivatives d;
  for (std::size_t k = 0; k < 4; ++k) d[k].assign(flat.begin() + k * n, flat.begin() + (k + 1) * n);
  return d;
}

std::vector<double> read_sized(const artifact::ArtifactReader& in, const std::string& name, std::size_t n) {
  std::vector<double> v = in.doubles(name);
  if (v.size() != n)
    throw Error::input("wrong size", {.file = in.path().string(), .key = "dataset '" + name + "'",
                                      .value = std::to_string(v.size()), .expected = std::to_string(n)});
  return v;
}

}  // namespace

void write_snapshot(artifact::ArtifactWriter& out, const EngineSnapshot& s, const std::string& g) {
  const std::string p = g + "/";
  out.write<std::uint64_t>(p + "counters",
                           std::vector<std::uint64_t>{s.step, s.rebuilds, s.contacts_made, s.contacts_broken,
                                                      s.touching, s.sliding},
                           "1", "step, neighbour rebuilds, contacts made, broken (not yet taken), touching, sliding");
  out.write<double>(p + "scalars", std::vector<double>{s.dt, s.width, s.energy_reference}, "",
                    "dt [time], periodic width [length], blow-up energy reference [energy]");
  out.write<std::uint8_t>(p + "scheme", std::vector<std::uint8_t>{static_cast<std::uint8_t>(s.scheme)}, "1",
                          "integrator: 0 = Gear 4-value, 1 = velocity Verlet");
  out.write<double>(p + "radius", s.radius, "length", "disc radii");
  out.write<std::uint8_t>(p + "fixed", s.fixed, "1", "1 = fixed bottom grain");
  write_derivatives(out, p + "x", s.x, "length", "horizontal position");
  write_derivatives(out, p + "y", s.y, "length", "vertical position");
  write_derivatives(out, p + "theta", s.theta, "radian", "orientation");
  out.write<double>(p + "force_x", s.fx, "force", "x force of the last evaluation");
  out.write<double>(p + "force_y", s.fy, "force", "y force of the last evaluation");
  out.write<double>(p + "torque", s.torque, "force*length", "torque of the last evaluation");
  out.write<double>(p + "external_fx", s.external_fx, "force", "applied external x force");
  out.write<double>(p + "external_fy", s.external_fy, "force", "applied external y force");
  out.write<double>(p + "x_ref", s.x_ref, "length", "x at the last neighbour-list build");
  out.write<double>(p + "y_ref", s.y_ref, "length", "y at the last neighbour-list build");

  const std::size_t m = s.pairs.size();
  std::vector<std::uint64_t> i(m), j(m);
  std::vector<double> shift(m), damping(m), xi(m), vt_previous(m);
  std::vector<std::uint8_t> touching(m), sliding(m);
  // v_t(t) of the trapezoid spring: only that law sets it, so a dataset of zeros is left out
  // and the state of the default law keeps its datasets (a -0.0 counts as set).
  bool any_vt_previous = false;
  for (std::size_t k = 0; k < m; ++k) {
    const ContactRecord& c = s.pairs[k];
    i[k] = c.i;
    j[k] = c.j;
    shift[k] = c.shift;
    damping[k] = c.damping;
    xi[k] = c.xi;
    vt_previous[k] = c.vt_previous;
    touching[k] = c.touching;
    sliding[k] = c.sliding;
    std::uint64_t bits;
    std::memcpy(&bits, &c.vt_previous, sizeof bits);
    any_vt_previous = any_vt_previous || bits != 0;
  }
  out.write<std::uint64_t>(p + "pairs/i", i, "1", "first disc of each candidate pair (i < j, sorted)");
  out.write<std::uint64_t>(p + "pairs/j", j, "1", "second disc of each candidate pair");
  out.write<double>(p + "pairs/shift", shift, "length", "periodic image: separation = x_j - x_i + shift");
  out.write<double>(p + "pairs/damping", damping, "force*time/length", "normal viscous coefficient of the pair");
  out.write<double>(p + "pairs/xi", xi, "length", "tangential spring, signed length along the tangent");
  if (any_vt_previous)
    out.write<double>(p + "pairs/vt_previous", vt_previous, "length/time",
                      "tangential velocity of the contact points at the pair's last evaluation "
                      "(trapezoid spring); absent: 0 for every pair");
  out.write<std::uint8_t>(p + "pairs/touching", touching, "1", "1 = in contact");
  out.write<std::uint8_t>(p + "pairs/sliding", sliding, "1", "1 = sliding (Coulomb cap reached)");
}

EngineSnapshot read_snapshot(const artifact::ArtifactReader& in, const std::string& g) {
  const std::string p = g + "/";
  EngineSnapshot s;
  const auto counters = in.uint64s(p + "counters");
  const auto scalars = in.doubles(p + "scalars");
  const auto scheme = in.uint8s(p + "scheme");
  if (counters.size() != 6 || scalars.size() != 3 || scheme.size() != 1 || scheme[0] > 1)
    throw Error::input("malformed engine state", {.file = in.path().string(), .key = "group '" + g + "'"});
  s.step = counters[0];
  s.rebuilds = counters[1];
  s.contacts_made = counters[2];
  s.contacts_broken = counters[3];
  s.touching = counters[4];
  s.sliding = counters[5];
  s.dt = scalars[0];
  s.width = scalars[1];
  s.energy_reference = scalars[2];
  s.scheme = scheme[0] == 0 ? Scheme::gear4 : Scheme::velocity_verlet;
  s.radius = in.doubles(p + "radius");
  const std::size_t n = s.radius.size();
  s.fixed = in.uint8s(p + "fixed");
  if (s.fixed.size() != n)
    throw Error::input("wrong size", {.file = in.path().string(), .key = "dataset '" + p + "fixed'"});
  s.x = read_derivatives(in, p + "x", n);
  s.y = read_derivatives(in, p + "y", n);
  s.theta = read_derivatives(in, p + "theta", n);
  s.fx = read_sized(in, p + "force_x", n);
  s.fy = read_sized(in, p + "force_y", n);
  s.torque = read_sized(in, p + "torque", n);
  s.external_fx = read_sized(in, p + "external_fx", n);
  s.external_fy = read_sized(in, p + "external_fy", n);
  s.x_ref = read_sized(in, p + "x_ref", n);
  s.y_ref = read_sized(in, p + "y_ref", n);

  const auto i = in.uint64s(p + "pairs/i");
  const std::size_t m = i.size();
  const auto j = in.uint64s(p + "pairs/j");
  const auto shift = read_sized(in, p + "pairs/shift", m);
  const auto damping = read_sized(in, p + "pairs/damping", m);
  const auto xi = read_sized(in, p + "pairs/xi", m);
  const auto vt_previous = in.has(p + "pairs/vt_previous") ? read_sized(in, p + "pairs/vt_previous", m)
                                                           : std::vector<double>(m, 0.0);
  const auto touching = in.uint8s(p + "pairs/touching");
  const auto sliding = in.uint8s(p + "pairs/sliding");
  if (j.size() != m || touching.size() != m || sliding.size() != m)
    throw Error::input("pair datasets of different lengths", {.file = in.path().string(), .key = "group '" + p + "pairs'"});
  s.pairs.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    if (i[k] >= j[k] || j[k] >= n || (k > 0 && (i[k] < i[k - 1] || (i[k] == i[k - 1] && j[k] <= j[k - 1]))))
      throw Error::input("pair list not sorted (i < j < discs)",
                         {.file = in.path().string(), .key = "dataset '" + p + "pairs/i'",
                          .value = "pair " + std::to_string(k)});
    s.pairs[k] = ContactRecord{.i = static_cast<std::uint32_t>(i[k]), .j = static_cast<std::uint32_t>(j[k]),
                               .shift = shift[k], .damping = damping[k], .xi = xi[k],
                               .vt_previous = vt_previous[k], .touching = touching[k], .sliding = sliding[k]};
  }
  return s;
}

namespace {

// The model's numbers, one dataset each under "<group>/<name>", its switches, one byte
// each in "<group>/switches", named in order by the dataset's description (their entries
// joined, each beginning with the switch's name), and the parts
// of its law other than the default, each the root text attribute "<group>.<name>" holding
// the part's name.
struct ModelWriter {
  artifact::ArtifactWriter& out;
  std::string group;
  std::vector<std::uint8_t> switches;
  std::string switch_descriptions;
  void value(const char* name, double v, const char* units, const char* description) {
    out.write<double>(group + "/" + name, std::vector<double>{v}, units, description);
  }
  template <class T>
  void option(const char* name, T v, int, const char* description) {
    // The reader finds a switch by the first word of its entry (switch_names below).
    const std::string entry = description;
    if (entry.rfind(name, 0) != 0 || (entry.size() > std::strlen(name) && entry[std::strlen(name)] != ' '))
      throw Error::internal("the description of switch '" + std::string(name) + "' does not begin with its name");
    switches.push_back(static_cast<std::uint8_t>(v));
    switch_descriptions += (switch_descriptions.empty() ? "" : ", ") + entry;
  }
  template <class T, class List>
  void part(const char* name, T v, List list, const char*) {
    const auto index = static_cast<std::uint8_t>(v);
    if (index != 0) out.attribute(group + "." + name, std::string(part_name(list, index)));
  }
};

// The switches' names in "<group>/switches": its description is the switches' entries
// joined by ", ", each entry the switch's name, then optionally a note in parentheses
// (which may hold commas).
std::vector<std::string> switch_names(const std::string& description) {
  std::vector<std::string> names;
  std::string entry;
  int depth = 0;
  const auto finish = [&] {
    names.push_back(entry.substr(0, entry.find(' ')));
    entry.clear();
  };
  for (std::size_t k = 0; k < description.size(); ++k) {
    const char c = description[k];
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (depth == 0 && c == ',' && k + 1 < description.size() && description[k + 1] == ' ') {
      finish();
      ++k;
      continue;
    }
    entry += c;
  }
  if (!entry.empty()) finish();
  return names;
}

// Reads each switch by its name in the dataset's description, wherever it stands; a
// switch the file does not name keeps its default (the model's as EngineParams{} has it),
// so that a model written before a switch existed reads as it was.
struct ModelReader {
  const artifact::ArtifactReader& in;
  std::string group;
  std::vector<std::uint8_t> switches;
  std::vector<std::string> names;  // distinct (read_engine_params checks)
  std::vector<bool> used;          // per name: a switch of the model
  void value(const char* name, double& v, const char*, const char*) {
    const std::string dataset = group + "/" + name;
    const auto values = in.doubles(dataset);
    if (values.size() != 1)
      throw Error::input("expected one value", {.file = in.path().string(), .key = "dataset '" + dataset + "'"});
    v = values[0];
  }
  template <class T>
  void option(const char* name, T& v, int choices, const char*) {
    const std::string dataset = group + "/switches";
    const std::size_t k = static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
    if (k == names.size()) return;
    used[k] = true;
    if (switches[k] >= choices)
      throw Error::input("switch out of range",
                         {.file = in.path().string(), .key = "dataset '" + dataset + "', switch " + name,
                          .value = std::to_string(switches[k]),
                          .expected = "0 to " + std::to_string(choices - 1)});
    if constexpr (std::is_same_v<T, bool>) v = switches[k] != 0;
    else v = static_cast<T>(switches[k]);
  }
  // Every switch of the file is one of the model's.
  void check_all_known() const {
    for (std::size_t m = 0; m < names.size(); ++m)
      if (!used[m])
        throw Error::input("unknown switch", {.file = in.path().string(), .key = "dataset '" + group + "/switches'",
                                              .value = names[m], .expected = "a switch of the model"});
  }
  // Absent: the list's first part; present: the name of one of the list's parts.
  template <class T, class List>
  void part(const char* name, T& v, List list, const char*) {
    const std::string attribute = group + "." + name;
    if (!in.attributes().contains(attribute)) {
      v = static_cast<T>(0);
      return;
    }
    const std::string text = in.text(attribute);
    const auto index = part_index(list, text);
    if (!index)
      throw Error::input("unknown part of the contact law",
                         {.file = in.path().string(), .key = "attribute '" + attribute + "'", .value = text,
                          .expected = "one of " + part_names(list)});
    v = static_cast<T>(*index);
  }
};

}  // namespace

void write_engine_params(artifact::ArtifactWriter& out, const EngineParams& e, const std::string& g) {
  ModelWriter w{out, g, {}, {}};
  EngineParams visited = e;  // visit() takes its members by reference; the writer only reads them
  visited.visit(w);
  out.write<std::uint8_t>(g + "/switches", w.switches, "1", w.switch_descriptions);
}

EngineParams read_engine_params(const artifact::ArtifactReader& in, const std::string& g) {
  EngineParams e;
  const std::string dataset = g + "/switches";
  ModelReader r{in, g, in.uint8s(dataset), switch_names(in.info(dataset).description), {}};
  r.used.assign(r.names.size(), false);
  for (std::size_t m = 0; m < r.names.size(); ++m)
    if (std::find(r.names.begin(), r.names.begin() + m, r.names[m]) != r.names.begin() + m)
      throw Error::input("switch named twice", {.file = in.path().string(), .key = "dataset '" + dataset + "'",
                                                .value = r.names[m]});
  if (r.names.size() != r.switches.size())
    throw Error::input("switches and their names of different counts",
                       {.file = in.path().string(), .key = "dataset '" + dataset + "'",
                        .value = std::to_string(r.switches.size()) + " switches, " + std::to_string(r.names.size()) +
                                 " names in the description",
                        .expected = "one name per switch"});
  e.visit(r);
  r.check_all_known();
  try {
    e.validate();
  } catch (const Error& err) {
    throw Error::input("invalid model parameters: " + err.message(), {.file = in.path().string(), .key = err.context().key});
  }
  return e;
}

Engine read_engine(const artifact::ArtifactReader& in) {
  const EngineParams params = read_engine_params(in);
  const EngineSnapshot snapshot = read_snapshot(in);
  try {
    return Engine(snapshot, params);
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::bad_input || !e.context().file.empty()) throw;
    ErrorContext where = e.context();
    where.file = in.path().string();
    throw Error::input(e.message(), where);
  }
}

void write_random_stream(artifact::ArtifactWriter& out, const std::string& name, const RandomStream& rng) {
  const auto& st = rng.state();
  out.write<std::uint64_t>(name, std::vector<std::uint64_t>(st.begin(), st.end()), "1",
                           "xoshiro256** state words (core/rng.hpp)");
}

RandomStream read_random_stream(const artifact::ArtifactReader& in, const std::string& name) {
  const auto words = in.uint64s(name);
  if (words.size() != 4)
    throw Error::input("wrong size", {.file = in.path().string(), .key = "dataset '" + name + "'",
                                      .value = std::to_string(words.size()), .expected = "4 state words"});
  return RandomStream::from_state({words[0], words[1], words[2], words[3]});
}

}  // namespace gsr::dem
