#include "formats/stiffness_artifact.hpp"

#include <array>
#include <cmath>
#include <span>
#include <limits>
#include <vector>

#include "core/error.hpp"
#include "core/workflow.hpp"

namespace gsr::response {

namespace {

constexpr const char* kPartNames[3] = {"whole", "lower_half", "upper_half"};
constexpr std::size_t kConstants = 5;  // C11, C13, C31, C33, C55
constexpr std::size_t kCounts = 5;     // free grains, measured contacts, iterations, at Coulomb, opened

std::array<double, kConstants> constants_of(double c11, double c13, double c31, double c33, double c55) {
  return {c11, c13, c31, c33, c55};
}

const MeasuredPart& part(const PackingStiffness& m, std::size_t k) {
  return k == 0 ? m.whole : k == 1 ? m.lower_half : m.upper_half;
}
MeasuredPart& part(PackingStiffness& m, std::size_t k) {
  return k == 0 ? m.whole : k == 1 ? m.lower_half : m.upper_half;
}

// A dataset the schema lists as optional but this record's `bands` requires.
void require(const artifact::ArtifactReader& in, const std::string& dataset, const std::string& why) {
  if (!in.has(dataset))
    throw Error::input("stiffness artifact incomplete",
                       {.file = in.path().string(), .key = "dataset '" + dataset + "'", .expected = why});
}

}  // namespace

void write_stiffness(artifact::ArtifactWriter& out, const std::string& preparation, std::int64_t sample,
                     const PackingStiffness& m) {
  out.attribute("preparation", preparation);
  out.attribute("sample", sample);
  out.attribute("bands", static_cast<std::int64_t>(m.bands));
  out.attribute("strain", m.options.strain);
  out.attribute("clamp_over_d", m.options.clamp_over_d);
  out.attribute("margin_over_d", m.options.margin_over_d);
  out.write<double>("layer/pressure", std::vector<double>{m.pressure}, "force/length",
                    "P: the mobile grains' weight per unit width");
  if (m.bands == 0) {
    std::vector<double> constants;
    std::vector<std::uint64_t> counts;
    std::vector<std::uint8_t> converged;
    for (std::size_t k = 0; k < 3; ++k) {
      const MeasuredPart& p = part(m, k);
      const NetworkStiffness& s = p.stiffness;
      const double nan = std::numeric_limits<double>::quiet_NaN();
      const auto c = p.measured ? constants_of(s.c11, s.c13, s.c31, s.c33, s.c55)
                                : std::array<double, kConstants>{nan, nan, nan, nan, nan};
      constants.insert(constants.end(), c.begin(), c.end());
      const std::array<std::uint64_t, kCounts> n = {s.free_grains, s.measured_contacts,
                                                    static_cast<std::uint64_t>(s.max_iterations), s.max_at_coulomb,
                                                    s.max_opened};
      counts.insert(counts.end(), n.begin(), n.end());
      converged.push_back(p.measured && s.converged ? 1 : 0);
      if (!p.measured) out.attribute(std::string("not_measured_") + kPartNames[k], p.not_measured);
    }
    out.write<double>("parts/constants", std::span<const double>(constants), {3, kConstants}, "force/length",
                      "[whole, lower half, upper half] x [C11, C13, C31, C33, C55]; NaN: not measured");
    out.write<std::uint64_t>("parts/counts", std::span<const std::uint64_t>(counts), {3, kCounts}, "1",
                             "parts x [free grains, measured contacts, polish iterations, at Coulomb, opened]");
    out.write<std::uint8_t>("parts/converged", converged, "1", "per part: every polish reached its tolerance");
    return;
  }
  const StiffnessProfile& f = m.profile;
  std::vector<double> constants, y_lo, y_hi, zz;
  std::vector<std::uint64_t> grains, contacts;
  for (const BandStiffness& b : f.bands) {
    const auto c = constants_of(b.c11, b.c13, b.c31, b.c33, b.c55);
    constants.insert(constants.end(), c.begin(), c.end());
    y_lo.push_back(b.y_lo);
    y_hi.push_back(b.y_hi);
    zz.push_back(b.zz_strain);
    grains.push_back(b.grains);
    contacts.push_back(b.contacts);
  }
  out.write<double>("bands/constants", std::span<const double>(constants), {f.bands.size(), kConstants},
                    "force/length", "per band [C11, C13, C31, C33, C55]");
  out.write<double>("bands/y_lo", y_lo, "length", "the band's lower edge");
  out.write<double>("bands/y_hi", y_hi, "length", "the band's upper edge");
  out.write<double>("bands/zz_strain", zz, "1", "the band's vertical strain per imposed vertical strain");
  out.write<std::uint64_t>("bands/grains", grains, "1", "free grains in the band");
  out.write<std::uint64_t>("bands/contacts", contacts, "1", "contacts whose midpoint lies in the band");
  out.write<double>("bands/frame", std::vector<double>{f.y_bottom, f.y_top}, "length",
                    "the mobile grains' extent [bottom, top], the bands' frame");
  out.write<std::uint64_t>("bands/status",
                           std::vector<std::uint64_t>{f.converged ? 1u : 0u, f.max_at_coulomb, f.max_opened}, "1",
                           "[every polish converged, contacts at Coulomb, contacts opened]");
}

StiffnessRecord read_stiffness(const artifact::ArtifactReader& in) {
  StiffnessRecord r;
  r.preparation = in.choice("preparation", kPreparations);
  r.sample = in.integer("sample");
  PackingStiffness& m = r.measured;
  const std::int64_t bands = in.integer("bands");
  if (bands < 0 || bands > 10000)
    throw Error::input("invalid band count", {.file = in.path().string(), .key = "attribute 'bands'",
                                              .value = std::to_string(bands), .expected = "0 .. 10000"});
  m.bands = static_cast<int>(bands);
  m.options.strain = in.number("strain");
  m.options.clamp_over_d = in.number("clamp_over_d");
  m.options.margin_over_d = in.number("margin_over_d");
  m.pressure = in.doubles("layer/pressure")[0];
  if (m.bands == 0) {
    for (const char* d : {"parts/constants", "parts/counts", "parts/converged"}) require(in, d, "with bands = 0");
    const auto constants = in.doubles("parts/constants");
    const auto counts = in.uint64s("parts/counts");
    const auto converged = in.uint8s("parts/converged");
    for (std::size_t k = 0; k < 3; ++k) {
      MeasuredPart& p = part(m, k);
      const std::string reason = std::string("not_measured_") + kPartNames[k];
      p.measured = !in.attributes().contains(reason);
      if (!p.measured) p.not_measured = in.text(reason);
      NetworkStiffness& s = p.stiffness;
      const double* c = constants.data() + k * kConstants;
      s.c11 = c[0], s.c13 = c[1], s.c31 = c[2], s.c33 = c[3], s.c55 = c[4];
      const std::uint64_t* n = counts.data() + k * kCounts;
      s.free_grains = n[0], s.measured_contacts = n[1], s.max_iterations = static_cast<int>(n[2]);
      s.max_at_coulomb = n[3], s.max_opened = n[4];
      s.converged = converged[k] != 0;
      if (p.measured && !(std::isfinite(s.c11) && std::isfinite(s.c13) && std::isfinite(s.c31) &&
                          std::isfinite(s.c33) && s.c33 != 0.0 && std::isfinite(s.c55)))
        throw Error::input("a part without a stiffness, and without the reason it was not measured",
                           {.file = in.path().string(), .key = "dataset 'parts/constants', attribute '" + reason + "'",
                            .value = std::string(kPartNames[k]), .expected = "finite constants, C33 != 0, or the attribute"});
    }
    return r;
  }
  for (const char* d : {"bands/constants", "bands/y_lo", "bands/y_hi", "bands/zz_strain", "bands/grains",
                        "bands/contacts", "bands/frame", "bands/status"})
    require(in, d, "with bands > 0");
  const auto constants = in.doubles("bands/constants");
  const auto y_lo = in.doubles("bands/y_lo"), y_hi = in.doubles("bands/y_hi"), zz = in.doubles("bands/zz_strain");
  const auto grains = in.uint64s("bands/grains"), contacts = in.uint64s("bands/contacts");
  if (y_lo.size() != static_cast<std::size_t>(m.bands))
    throw Error::input("band datasets of another length than the attribute 'bands'",
                       {.file = in.path().string(), .key = "dataset 'bands/y_lo'", .value = std::to_string(y_lo.size()),
                        .expected = std::to_string(m.bands)});
  StiffnessProfile& f = m.profile;
  for (std::size_t b = 0; b < y_lo.size(); ++b) {
    BandStiffness s;
    const double* c = constants.data() + b * kConstants;
    s.c11 = c[0], s.c13 = c[1], s.c31 = c[2], s.c33 = c[3], s.c55 = c[4];
    s.y_lo = y_lo[b], s.y_hi = y_hi[b], s.zz_strain = zz[b], s.grains = grains[b], s.contacts = contacts[b];
    f.bands.push_back(s);
  }
  const auto frame = in.doubles("bands/frame");
  f.y_bottom = frame[0], f.y_top = frame[1];
  if (!(f.y_top > f.y_bottom))
    throw Error::input("an empty band frame", {.file = in.path().string(), .key = "dataset 'bands/frame'",
                                               .expected = "bottom < top"});
  const auto status = in.uint64s("bands/status");
  f.converged = status[0] != 0, f.max_at_coulomb = status[1], f.max_opened = status[2];
  return r;
}

}  // namespace gsr::response
