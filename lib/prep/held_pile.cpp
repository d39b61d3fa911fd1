#include "prep/held_pile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "prep/grain_by_grain.hpp"

namespace gsr::prep {

namespace {

bool pair_order(const dem::ContactRecord& a, const dem::ContactRecord& b) {
  return a.i < b.i || (a.i == b.i && a.j < b.j);
}

// x brought into [0, W) (positions are not wrapped between neighbour-list builds).
double wrapped(double x, double width) { return x - width * std::floor(x / width); }

}  // namespace

HeldPile::HeldPile(const dem::EngineSnapshot& start, const HoldParams& hold, const dem::EngineParams& model,
                   double d_max)
    : hold_(hold), model_(model), d_max_(d_max), pile_(start), held_(start.radius.size(), 0) {
  start_engine();
}

HeldPile::HeldPile(HeldPileState state, const HoldParams& hold, const dem::EngineParams& model, double d_max)
    : hold_(hold), model_(model), d_max_(d_max), pile_(std::move(state.pile)), held_(std::move(state.held)),
      held_force_(std::move(state.held_force)), releases_(state.releases), wakes_(state.wakes) {
  const std::size_t n = pile_.radius.size();
  if (held_.size() != n) throw Error::internal("a held pile's state with " + std::to_string(held_.size()) +
                                               " hold flags for " + std::to_string(n) + " discs");
  for (const auto& f : held_force_)
    if (f.size() > n) throw Error::internal("a held pile's state with more held loads than discs");
  start_engine();
}

HeldPileState HeldPile::state() const {
  if (engine_->step_count() != pile_.step)
    throw Error::internal("a held pile's state asked for after its engine ran (take it after add_disc)");
  HeldPileState s{pile_, held_, held_force_, releases_, wakes_};
  // The loads of discs never held are zero, as release_reloaded_grains pads them.
  for (auto& f : s.held_force) f.resize(pile_.radius.size(), 0.0);
  return s;
}

double HeldPile::disc_mass(std::size_t g) const {
  return model_.density * dem::pi * pile_.radius[g] * pile_.radius[g];
}

std::size_t HeldPile::held_count() const {
  return static_cast<std::size_t>(std::count(held_.begin(), held_.end(), std::uint8_t{1}));
}

void HeldPile::take_engine_state() {
  const dem::EngineSnapshot s = engine_->snapshot();
  const std::size_t n = pile_.radius.size();
  std::vector<std::uint8_t> moving(n, 0);  // mobile in the engine: the engine's pairs are theirs
  for (std::size_t e = 0; e < ids_.size(); ++e) {
    const std::uint32_t g = ids_[e];
    for (int k = 0; k < 4; ++k) {
      pile_.x[k][g] = s.x[k][e];
      pile_.y[k][g] = s.y[k][e];
      pile_.theta[k][g] = s.theta[k][e];
    }
    pile_.fx[g] = s.fx[e];
    pile_.fy[g] = s.fy[e];
    pile_.torque[g] = s.torque[e];
    pile_.x_ref[g] = s.x_ref[e];
    pile_.y_ref[g] = s.y_ref[e];
    moving[g] = s.fixed[e] ? 0 : 1;
  }
  // Pairs with a moving end are the engine's (it may have made or dropped candidates);
  // the others (held with held or bottom) keep their history here.
  std::vector<dem::ContactRecord> pairs;
  pairs.reserve(pile_.pairs.size() + s.pairs.size());
  for (const dem::ContactRecord& p : pile_.pairs)
    if (!moving[p.i] && !moving[p.j]) pairs.push_back(p);
  // A pair's damping is that of its two discs as they really are: one the engine made with
  // a boundary disc got the coefficient of a contact with a fixed grain (the pile's own
  // pairs have theirs already).
  const auto mass = [&](std::uint32_t g) { return disc_mass(g); };
  for (dem::ContactRecord p : s.pairs) {
    p.i = ids_[p.i];
    p.j = ids_[p.j];
    p.damping = dem::damping_coefficient(
        model_.contact, dem::effective_mass(mass(p.i), pile_.fixed[p.i], mass(p.j), pile_.fixed[p.j]));
    pairs.push_back(p);
  }
  std::sort(pairs.begin(), pairs.end(), pair_order);
  pile_.pairs = std::move(pairs);
  pile_.step = s.step;
  pile_.rebuilds = s.rebuilds;
  pile_.contacts_made = s.contacts_made;
  pile_.contacts_broken = s.contacts_broken;
  pile_.touching = s.touching;
  pile_.sliding = s.sliding;
}

std::vector<std::uint8_t> HeldPile::deep_grains() const {
  const std::size_t n = pile_.radius.size();
  const double width = pile_.width;
  // The free surface: the highest disc top over bins one largest diameter wide.
  const auto bins = static_cast<std::size_t>(std::max(1.0, std::floor(width / d_max_)));
  const double bin_width = width / static_cast<double>(bins);
  std::vector<double> top(bins, -std::numeric_limits<double>::infinity());
  const auto bin_range = [&](double x, double half, auto&& visit) {
    const auto lo = static_cast<std::int64_t>(std::floor((x - half) / bin_width));
    const auto hi = static_cast<std::int64_t>(std::floor((x + half) / bin_width));
    for (std::int64_t b = lo; b <= hi; ++b)
      visit(static_cast<std::size_t>(((b % std::int64_t(bins)) + std::int64_t(bins)) % std::int64_t(bins)));
  };
  for (std::size_t g = 0; g < n; ++g) {
    const double t = pile_.y[0][g] + pile_.radius[g];
    bin_range(wrapped(pile_.x[0][g], width), pile_.radius[g], [&](std::size_t b) { top[b] = std::max(top[b], t); });
  }
  const double depth = hold_.depth_over_d_max * d_max_;
  std::vector<std::uint8_t> deep(n, 0);
  for (std::size_t g = 0; g < n; ++g) {
    if (pile_.fixed[g]) continue;
    double surface = -std::numeric_limits<double>::infinity();
    bin_range(wrapped(pile_.x[0][g], width), d_max_, [&](std::size_t b) { surface = std::max(surface, top[b]); });
    deep[g] = surface - (pile_.y[0][g] + pile_.radius[g]) > depth;
  }
  return deep;
}

bool HeldPile::outside_active_region(std::size_t g, double spot_x) const {
  if (!hold_.active_region) return false;
  double dx = pile_.x[0][g] - spot_x;
  dx -= pile_.width * std::floor(dx / pile_.width + 0.5);  // minimum image
  return std::fabs(dx) > hold_.active_region->half_width_over_d_max * d_max_;
}

std::vector<std::uint32_t> HeldPile::hold_resting_grains(const std::vector<std::uint8_t>& deep, double spot_x) {
  std::vector<std::uint32_t> newly_held;
  const std::size_t n = pile_.radius.size();
  const double rest = hold_.rest_speed * std::sqrt(model_.gravity * d_max_) * model_.dt;  // per step, as q[1]
  std::vector<std::uint8_t> at_rest(n, 0);
  for (std::size_t g = 0; g < n; ++g) {
    const double speed = std::sqrt(pile_.x[1][g] * pile_.x[1][g] + pile_.y[1][g] * pile_.y[1][g]);
    at_rest[g] = pile_.fixed[g] || held_[g] || (speed < rest && std::fabs(pile_.theta[1][g]) * pile_.radius[g] < rest);
  }
  // Outside the active region a grain is held only when what it rests on is at rest too:
  // a surface grain held on a grain that still moves would be left hanging.
  std::vector<std::uint8_t> settled = at_rest;
  if (hold_.active_region)
    for (const dem::ContactRecord& p : pile_.pairs)
      if (p.touching) {
        settled[p.i] = settled[p.i] && at_rest[p.j];
        settled[p.j] = settled[p.j] && at_rest[p.i];
      }
  for (std::size_t g = 0; g < n; ++g) {
    if (pile_.fixed[g] || held_[g] || !at_rest[g]) continue;
    if (!deep[g] && !(outside_active_region(g, spot_x) && settled[g])) continue;
    held_[g] = 1;
    newly_held.push_back(static_cast<std::uint32_t>(g));
    for (int k = 1; k < 4; ++k) pile_.x[k][g] = pile_.y[k][g] = pile_.theta[k][g] = 0.0;
  }
  return newly_held;
}

void HeldPile::net_forces() {
  const std::size_t n = pile_.radius.size();
  const double h = pile_.dt, width = pile_.width;
  for (auto& f : force_) f.assign(n, 0.0);
  std::vector<double> torque(n, 0.0);
  for (std::uint32_t g = 0; g < n; ++g) force_[1][g] = -disc_mass(g) * model_.gravity;
  for (const dem::ContactRecord& pair : pile_.pairs) {
    if (!pair.touching) continue;
    const std::uint32_t i = pair.i, j = pair.j;
    double dx = pile_.x[0][j] - pile_.x[0][i];
    dx -= width * std::floor(dx / width + 0.5);  // held pairs may predate a wrap: minimum image
    const double dy = pile_.y[0][j] - pile_.y[0][i];
    // Divides, where dem::pair_geometry multiplies by the reciprocal: the rounding of this
    // force reaches the deposits, which change only with the deposition (docs/architecture.md).
    const double dist = std::sqrt(dx * dx + dy * dy);
    const double delta = pile_.radius[i] + pile_.radius[j] - dist;
    if (delta < 0.0) continue;
    dem::ContactRecord copy = pair;  // the law is evaluated, the history left as it is
    const dem::ContactForce f = dem::evaluate_contact(
        model_.contact, dx / dist, dy / dist, delta, pile_.radius[i], pile_.radius[j],
        (pile_.x[1][j] - pile_.x[1][i]) / h, (pile_.y[1][j] - pile_.y[1][i]) / h, pile_.theta[1][i] / h,
        pile_.theta[1][j] / h, 0.0, copy);
    force_[0][i] -= f.fx;
    force_[1][i] -= f.fy;
    force_[0][j] += f.fx;
    force_[1][j] += f.fy;
    torque[i] += f.torque_i;
    torque[j] += f.torque_j;
  }
  for (std::size_t g = 0; g < n; ++g) force_[2][g] = torque[g] / pile_.radius[g];
}

bool HeldPile::release_reloaded_grains(const std::vector<std::uint32_t>& newly_held) {
  if (!(hold_.release_force_change > 0.0)) return false;
  const std::size_t n = pile_.radius.size();
  for (auto& f : held_force_) f.resize(n, 0.0);
  net_forces();
  std::vector<std::uint8_t> is_new(n, 0);
  for (std::uint32_t g : newly_held) {  // the load it is held under
    is_new[g] = 1;
    for (int c = 0; c < 3; ++c) held_force_[c][g] = force_[c][g];
  }
  for (std::size_t g = 0; g < n; ++g) {
    if (!held_[g] || is_new[g]) continue;
    const double mass = disc_mass(g);
    const double limit = hold_.release_force_change * mass * model_.gravity;
    double change2 = 0.0;
    for (int c = 0; c < 3; ++c) change2 += (force_[c][g] - held_force_[c][g]) * (force_[c][g] - held_force_[c][g]);
    if (change2 <= limit * limit) continue;
    set_free(g);
    ++releases_;
  }
  return true;
}

void HeldPile::set_free(std::size_t g) {
  // It starts from rest under the force it now feels (q[2] = h^2 a / 2; force_ is current).
  const double h = pile_.dt, mass = disc_mass(g);
  held_[g] = 0;
  pile_.x[2][g] = 0.5 * h * h * force_[0][g] / mass;
  pile_.y[2][g] = 0.5 * h * h * force_[1][g] / mass;
  pile_.theta[2][g] = 0.5 * h * h * force_[2][g] * pile_.radius[g] / (0.5 * mass * pile_.radius[g] * pile_.radius[g]);
}

void HeldPile::wake_landing_site(const std::vector<std::uint8_t>& deep, double spot_x, bool forces_current) {
  if (!hold_.active_region) return;
  // A held grain whose every contact has gone (what it rested on moved away, more often
  // with the surface held too) falls again: its load changed by exactly its weight, which
  // the release misses.
  std::vector<std::uint8_t> touching(pile_.radius.size(), 0);
  for (const dem::ContactRecord& p : pile_.pairs)
    if (p.touching) touching[p.i] = touching[p.j] = 1;
  bool first = true;
  for (std::size_t g = 0; g < pile_.radius.size(); ++g) {
    if (!held_[g] || (touching[g] && (deep[g] || outside_active_region(g, spot_x)))) continue;
    if (first && !forces_current) net_forces();
    first = false;
    set_free(g);
    ++wakes_;
  }
}

void HeldPile::start_engine() {
  const std::size_t n = pile_.radius.size();
  const double width = pile_.width;
  std::vector<std::uint8_t> active(n, 0), in_engine(n, 0);
  for (std::size_t g = 0; g < n; ++g) active[g] = !pile_.fixed[g] && !held_[g];

  // Boundary: held grains closer than boundary_over_d_max d_max (surface to surface) to an
  // active grain, found through cells at least that reach plus two radii wide, so that
  // the 3 x 3 cells around a held grain hold every active grain that can be that close.
  // The reach exceeds the Verlet skin, so every candidate pair of an active grain has
  // both its discs in the engine.
  const double reach = hold_.boundary_over_d_max * d_max_;
  const double cell = reach + d_max_;
  const auto nx = static_cast<std::size_t>(std::max(1.0, std::floor(width / cell)));
  const double cell_w = width / static_cast<double>(nx);
  double y_min = std::numeric_limits<double>::infinity(), y_max = -y_min;
  for (std::size_t g = 0; g < n; ++g) {
    y_min = std::min(y_min, pile_.y[0][g]);
    y_max = std::max(y_max, pile_.y[0][g]);
  }
  const auto ny = static_cast<std::size_t>(std::floor((y_max - y_min) / cell)) + 1;
  std::vector<std::vector<std::uint32_t>> cells(nx * ny);
  const auto cell_x = [&](double x) { return std::min(nx - 1, static_cast<std::size_t>(wrapped(x, width) / cell_w)); };
  const auto cell_y = [&](double y) { return std::min(ny - 1, static_cast<std::size_t>((y - y_min) / cell)); };
  for (std::size_t g = 0; g < n; ++g)
    if (active[g]) cells[cell_y(pile_.y[0][g]) * nx + cell_x(pile_.x[0][g])].push_back(static_cast<std::uint32_t>(g));
  for (std::size_t g = 0; g < n; ++g) {
    in_engine[g] = pile_.fixed[g] || active[g];
    if (!held_[g]) continue;
    const std::size_t cx = cell_x(pile_.x[0][g]), cy = cell_y(pile_.y[0][g]);
    for (std::size_t dy = 0; dy < 3 && !in_engine[g]; ++dy) {
      if (cy + dy < 1 || cy + dy - 1 >= ny) continue;
      for (std::size_t dx = 0; dx < 3 && !in_engine[g]; ++dx)
        for (std::uint32_t a : cells[(cy + dy - 1) * nx + (cx + nx + dx - 1) % nx]) {
          double sx = pile_.x[0][a] - pile_.x[0][g];
          sx -= width * std::floor(sx / width + 0.5);
          const double sy = pile_.y[0][a] - pile_.y[0][g];
          const double cut = pile_.radius[a] + pile_.radius[g] + reach;
          if (sx * sx + sy * sy < cut * cut) {
            in_engine[g] = 1;
            break;
          }
        }
    }
  }

  ids_.clear();
  std::vector<std::int64_t> index(n, -1);
  for (std::size_t g = 0; g < n; ++g)
    if (in_engine[g]) {
      index[g] = static_cast<std::int64_t>(ids_.size());
      ids_.push_back(static_cast<std::uint32_t>(g));
    }

  dem::EngineSnapshot s;
  s.step = pile_.step;
  s.dt = pile_.dt;
  s.width = pile_.width;
  s.scheme = pile_.scheme;
  s.rebuilds = pile_.rebuilds;
  s.energy_reference = pile_.energy_reference;
  s.contacts_made = pile_.contacts_made;
  s.contacts_broken = pile_.contacts_broken;
  s.touching = pile_.touching;
  s.sliding = pile_.sliding;
  for (std::uint32_t g : ids_) {
    s.radius.push_back(pile_.radius[g]);
    s.fixed.push_back(pile_.fixed[g] || held_[g] ? 1 : 0);
    for (int k = 0; k < 4; ++k) {
      s.x[k].push_back(pile_.x[k][g]);
      s.y[k].push_back(pile_.y[k][g]);
      s.theta[k].push_back(pile_.theta[k][g]);
    }
    s.fx.push_back(pile_.fx[g]);
    s.fy.push_back(pile_.fy[g]);
    s.torque.push_back(pile_.torque[g]);
    s.external_fx.push_back(pile_.external_fx[g]);
    s.external_fy.push_back(pile_.external_fy[g]);
    s.x_ref.push_back(pile_.x_ref[g]);
    s.y_ref.push_back(pile_.y_ref[g]);
  }
  for (dem::ContactRecord p : pile_.pairs) {
    if (index[p.i] < 0 || index[p.j] < 0 || !(active[p.i] || active[p.j])) continue;
    p.i = static_cast<std::uint32_t>(index[p.i]);
    p.j = static_cast<std::uint32_t>(index[p.j]);
    s.pairs.push_back(p);
  }
  // Discs that were outside the engine may now be within reach: rebuild at the first step.
  s.x_ref[0] = s.x[0][0] + model_.skin;
  engine_ = std::make_unique<dem::Engine>(s, model_);
}

void HeldPile::add_disc(double r, const std::function<Spot(const PileView&)>& place) {
  take_engine_state();
  // The spot first (it depends on the positions only), so that the active region can follow it.
  const Spot spot = place({pile_.x[0], pile_.y[0], pile_.radius, pile_.width});
  const std::vector<std::uint8_t> deep = deep_grains();
  const bool forces_current = release_reloaded_grains(hold_resting_grains(deep, spot.x));
  wake_landing_site(deep, spot.x, forces_current);
  add_disc_at_rest(pile_, model_, r, spot.x, spot.y);
  held_.push_back(0);
  start_engine();
}

bool HeldPile::boundary_outrun() const {
  const dem::ParticleState& s = engine_->state();
  const double limit = 0.5 * hold_.boundary_over_d_max * d_max_, w = pile_.width;
  for (std::size_t e = 0; e < ids_.size(); ++e) {
    if (s.fixed[e]) continue;
    double dx = s.x[0][e] - pile_.x[0][ids_[e]];
    dx -= w * std::floor(dx / w + 0.5);  // the engine may have wrapped it
    const double dy = s.y[0][e] - pile_.y[0][ids_[e]];
    if (dx * dx + dy * dy > limit * limit) return true;
  }
  return false;
}

void HeldPile::refresh_boundary() {
  take_engine_state();
  start_engine();
}

dem::EngineSnapshot HeldPile::release() {
  take_engine_state();
  std::fill(held_.begin(), held_.end(), std::uint8_t{0});
  dem::EngineSnapshot all = pile_;
  // Pairs kept here may date from before an engine wrapped one of their discs into
  // [0, W): their periodic image is taken again, and the contacts counted over all pairs.
  const double w = all.width;
  all.touching = all.sliding = 0;
  for (dem::ContactRecord& p : all.pairs) {
    const double raw = all.x[0][p.j] - all.x[0][p.i];
    p.shift = raw > 0.5 * w ? -w : (raw < -0.5 * w ? w : 0.0);
    all.touching += p.touching;
    all.sliding += p.sliding;
  }
  all.x_ref[0] = all.x[0][0] + model_.skin;  // held pairs never built are found at the first step
  return all;
}

}  // namespace gsr::prep
