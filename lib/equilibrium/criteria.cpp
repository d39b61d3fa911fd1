#include "equilibrium/criteria.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace gsr::equilibrium {
namespace {

std::string sci(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

}  // namespace

Thresholds thresholds_for(const EquilibriumParams& p, const dem::Engine& engine) {
  const dem::ParticleState& s = engine.state();
  double mass = 0.0, diameter = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (!s.fixed[i]) {
      mass += s.mass[i];
      diameter += 2.0 * s.radius[i];
      ++n;
    }
  const double g = engine.total_weight() / (mass > 0.0 ? mass : 1.0);
  const double scale = n > 0 ? (mass / static_cast<double>(n)) * g * (diameter / static_cast<double>(n)) : 0.0;
  return {.weight_tolerance = p.weight_tolerance,
          .min_contacts = static_cast<std::uint32_t>(p.min_contacts_per_grain),
          .kinetic_energy_per_grain = p.kinetic_energy_per_grain * scale};
}

CriterionResult no_contact_changes(const EquilibriumSample& s) {
  const bool ok = s.contacts_made == 0 && s.contacts_broken == 0;
  return {ok, "(1) " + std::to_string(s.contacts_made) + " contacts made, " +
                  std::to_string(s.contacts_broken) + " broken in the period"};
}

CriterionResult no_sliding(const EquilibriumSample& s) {
  return {s.sliding == 0, "(2) " + std::to_string(s.sliding) + " sliding contacts"};
}

CriterionResult bottom_carries_load(const EquilibriumSample& s, const Thresholds& t) {
  // In equilibrium the grains push the bottom with exactly the load (both point down).
  const double rx = s.bottom_force_x - s.load_x, ry = s.bottom_force_y - s.load_y;
  const double load = std::sqrt(s.load_x * s.load_x + s.load_y * s.load_y);
  const double off = load > 0.0 ? std::sqrt(rx * rx + ry * ry) / load : std::numeric_limits<double>::infinity();
  return {off <= t.weight_tolerance,
          "(3) bottom force off the load by " + sci(off) + " (tolerance " + sci(t.weight_tolerance) + ")"};
}

CriterionResult enough_contacts(const EquilibriumSample& s, const Thresholds& t) {
  return {s.grains > 0 && s.grains_below_min == 0,
          "(4) " + std::to_string(s.grains_below_min) + " grains with fewer than " +
              std::to_string(t.min_contacts) + " contacts (fewest: " + std::to_string(s.min_contacts) + ")"};
}

CriterionResult at_rest(const EquilibriumSample& s, const Thresholds& t) {
  return {s.kinetic_energy_per_grain < t.kinetic_energy_per_grain,
          "(5) kinetic energy per grain " + sci(s.kinetic_energy_per_grain) + " (threshold " +
              sci(t.kinetic_energy_per_grain) + ")"};
}

std::array<CriterionResult, 5> evaluate(const EquilibriumSample& s, const Thresholds& t) {
  return {no_contact_changes(s), no_sliding(s), bottom_carries_load(s, t), enough_contacts(s, t), at_rest(s, t)};
}

bool all_hold(const std::array<CriterionResult, 5>& results) {
  for (const auto& r : results)
    if (!r.holds) return false;
  return true;
}

std::string summary(const std::array<CriterionResult, 5>& results) {
  std::string text;
  for (const auto& r : results)
    if (!r.holds) text += (text.empty() ? "failing: " : "; ") + r.detail;
  return text.empty() ? "all five tests hold" : text;
}

EquilibriumSample observe(const dem::Engine& engine, const dem::ContactChanges& period,
                          std::uint32_t min_contacts) {
  EquilibriumSample s;
  s.contacts_made = period.made;
  s.contacts_broken = period.broken;
  s.sliding = engine.sliding_contacts();
  // Forces on the fixed grains are what the grains exert on the bottom.
  const dem::Vec2 bottom = engine.total_force_on_fixed();
  s.bottom_force_x = bottom.x;
  s.bottom_force_y = bottom.y;
  const dem::ParticleState& st = engine.state();
  s.load_x = 0.0;
  s.load_y = -engine.total_weight();
  const auto external = engine.total_external_force();
  s.load_x += external.x;
  s.load_y += external.y;
  const auto z = engine.contacts_per_disc();
  s.min_contacts = std::numeric_limits<std::uint32_t>::max();
  for (std::size_t i = 0; i < st.size(); ++i) {
    if (st.fixed[i]) continue;
    ++s.grains;
    s.min_contacts = std::min(s.min_contacts, z[i]);
    if (z[i] < min_contacts) ++s.grains_below_min;
  }
  if (s.grains == 0) s.min_contacts = 0;
  s.kinetic_energy_per_grain = s.grains > 0 ? engine.kinetic_energy() / static_cast<double>(s.grains) : 0.0;
  return s;
}

}  // namespace gsr::equilibrium
