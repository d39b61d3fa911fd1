#include "response/overload.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <set>

#include "core/det_math.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "equilibrium/criteria.hpp"

namespace gsr::response {

namespace {

std::string polish_problem(const PolishResult& p) {
  std::string why;
  auto add = [&](const std::string& s) { why += (why.empty() ? "" : "; ") + s; };
  if (!p.converged)
    add("static iterations did not converge (residual " + std::to_string(p.max_residual) + " after " +
        std::to_string(p.iterations) + " iterations)");
  if (p.opened) add(std::to_string(p.opened) + " contacts open at static equilibrium");
  if (p.new_overlaps) add(std::to_string(p.new_overlaps) + " new contacts at static equilibrium");
  return why;
}

// Bottom forces and contact forces of a static state.
void record_static(const StaticNetwork& net, const StaticState& s, const std::vector<double>& ext_fx,
                   const std::vector<double>& ext_fy, const std::vector<std::uint32_t>& bottom,
                   std::vector<double>& bottom_fx, std::vector<double>& bottom_fy, std::vector<double>& fn,
                   std::vector<double>& ft) {
  const StaticForces f = net.forces(s, ext_fx, ext_fy);
  bottom_fx.clear();
  bottom_fy.clear();
  for (std::uint32_t i : bottom) {
    bottom_fx.push_back(f.fx[i]);
    bottom_fy.push_back(f.fy[i]);
  }
  fn = f.f_n;
  ft = f.f_t;
}

// Keeps the count of distinct contacts that slid at some step and of sliding contact-steps.
struct SlidingTracker {
  std::set<std::uint64_t> seen;
  std::uint64_t contact_steps = 0;
  void observe(const dem::Engine& e) {
    const std::size_t n = e.sliding_contacts();
    if (n == 0) return;
    contact_steps += n;
    for (const dem::ContactRecord& c : e.pairs())
      if (c.touching && c.sliding) seen.insert((std::uint64_t(c.i) << 32) | c.j);
  }
};

// Contacts of one network missing from the other, by pair (i, j).
void compare_networks(const Reference& ref, const OverloadResult& r, Audit& audit) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> before, after;
  const auto& reference = ref.network->contacts();
  for (const auto& c : reference) before.insert({c.i, c.j});
  for (const auto& c : r.contacts) after.insert({c.i, c.j});
  for (std::size_t k = 0; k < reference.size(); ++k)
    if (!after.contains({reference[k].i, reference[k].j})) {
      ++audit.network_lost;
      audit.largest_changed_force = std::max(audit.largest_changed_force, ref.contact_fn[k]);
    }
  for (std::size_t k = 0; k < r.contacts.size(); ++k)
    if (!before.contains({r.contacts[k].i, r.contacts[k].j})) {
      ++audit.network_gained;
      audit.largest_changed_force = std::max(audit.largest_changed_force, r.contact_fn[k]);
    }
}

}  // namespace

std::string Audit::reasons() const {
  std::string why;
  auto add = [&](const std::string& s) { why += (why.empty() ? "" : "; ") + s; };
  if (contacts_made || contacts_broken)
    add(std::to_string(contacts_made) + " contacts made, " + std::to_string(contacts_broken) + " broken");
  if (!relaxed) add("no equilibrium within equilibrium.max_steps");
  if (linearity_failed) add("the responses to F0 and F0/2 are not proportional");
  if (new_at_coulomb) add(std::to_string(new_at_coulomb) + " more contacts at the Coulomb limit (static method)");
  const std::string p = polish_problem(polish);
  if (!p.empty()) add(p);
  return why;
}

Reference make_reference(const dem::EngineSnapshot& packing, const dem::EngineParams& model,
                         double polish_tolerance_over_weight) {
  Reference ref;
  ref.model = model;
  ref.snapshot = packing;
  ref.mean_weight = mean_grain_weight(packing, model);
  ref.polish = polish_snapshot(ref.snapshot, model, polish_tolerance_over_weight * ref.mean_weight);
  if (!(ref.polish.converged && ref.polish.network_intact()))
    throw Error::input("the packing is not in static equilibrium on its contact network: " + polish_problem(ref.polish),
                       {"", "engine/pairs", "", "an equilibrated packing (equilibrate's output)"});
  auto network = std::make_shared<StaticNetwork>(ref.snapshot, model);
  StaticState s = network->state();
  network->factorize(s);
  for (std::size_t i = 0; i < packing.radius.size(); ++i)
    if (packing.fixed[i]) ref.bottom.push_back(static_cast<std::uint32_t>(i));
  record_static(*network, s, packing.external_fx, packing.external_fy, ref.bottom, ref.bottom_fx, ref.bottom_fy,
                ref.contact_fn, ref.contact_ft);
  ref.network = std::move(network);
  return ref;
}

OverloadResult run_overload(const Reference& ref, const LoadPoint& point, const OverloadSpec& spec) {
  OverloadResult out;
  out.point = point;
  const double angle = spec.direction_deg * (dem::pi / 180.0);
  out.force_x = spec.force * det::sin(angle);
  out.force_y = -spec.force * det::cos(angle);
  const std::size_t n = ref.snapshot.radius.size();
  std::vector<double> ext_fx = ref.snapshot.external_fx, ext_fy = ref.snapshot.external_fy;
  ext_fx[point.disc] += out.force_x;
  ext_fy[point.disc] += out.force_y;
  const double tolerance = spec.polish_tolerance_over_weight * ref.mean_weight;

  if (spec.method == "static" || spec.method == "static-sliding") {
    // One back-substitution on the reference factorization, then modified Newton on the
    // same factorization for the geometric nonlinearity.
    const StaticNetwork& net = *ref.network;
    StaticState s = net.state();
    std::vector<double> fx(n, 0.0), fy(n, 0.0), ux, uy, ut;
    fx[point.disc] = out.force_x;
    fy[point.disc] = out.force_y;
    const std::vector<std::int8_t> reference_regimes = net.regimes(s);
    net.linear_response(s, fx, fy, ux, uy, ut);
    net.displace(s, ux, uy, ut);
    if (spec.polish)
      out.audit.polish = net.polish(s, ext_fx, ext_fy, tolerance, 20, /*reuse=*/true, &reference_regimes);
    // The static solve cannot follow a contact that starts to slide: one more contact at
    // the cap than in the reference means the overload left the sticking network.
    if (out.audit.polish.at_coulomb > ref.polish.at_coulomb)
      out.audit.new_at_coulomb = out.audit.polish.at_coulomb - ref.polish.at_coulomb;
    if (spec.method == "static-sliding" && out.audit.new_at_coulomb > 0 && spec.polish) {
      // Let them slide. If the network cannot hold with them sliding (Newton does not
      // converge, or the stiffness is singular: a grain is left free), the overload keeps
      // its sticking answer and stays excluded by new_at_coulomb: it rearranges the packing.
      StaticState sliding = s;
      PolishResult p;
      bool held = false;
      try {
        p = net.polish(sliding, ext_fx, ext_fy, tolerance, 20, /*reuse=*/true);
        held = p.converged;
      } catch (const Error&) {
        held = false;
      }
      if (held) {
        p.iterations += out.audit.polish.iterations;
        out.audit.polish = p;
        s = std::move(sliding);
        out.audit.new_at_coulomb = 0;
        if (p.at_coulomb > ref.polish.at_coulomb) out.audit.sliding_contacts = p.at_coulomb - ref.polish.at_coulomb;
      }
    }
    out.contacts = net.contacts();
    record_static(net, s, ext_fx, ext_fy, ref.bottom, out.bottom_fx, out.bottom_fy, out.contact_fn, out.contact_ft);
    return out;
  }

  dem::Engine engine(ref.snapshot, ref.model);
  const double base_fx = ref.snapshot.external_fx[point.disc], base_fy = ref.snapshot.external_fy[point.disc];
  engine.take_contact_changes();
  SlidingTracker sliding;
  const auto ramp = static_cast<std::uint64_t>(spec.ramp_steps);
  for (std::uint64_t k = 1; k <= ramp; ++k) {
    const double frac = static_cast<double>(k) / static_cast<double>(ramp);
    engine.set_external_force(point.disc, base_fx + frac * out.force_x, base_fy + frac * out.force_y);
    engine.step();
    sliding.observe(engine);
  }
  out.audit.ramp_steps = ramp;
  dem::ContactChanges changes = engine.take_contact_changes();
  out.audit.contacts_made = changes.made;
  out.audit.contacts_broken = changes.broken;

  const auto thresholds = equilibrium::thresholds_for(spec.equilibrium, engine);
  const auto period = static_cast<std::uint64_t>(spec.equilibrium.check_every_steps);
  const auto budget = static_cast<std::uint64_t>(spec.equilibrium.max_steps);
  out.audit.relaxed = false;
  std::uint64_t steps = 0;
  while (steps < budget) {
    for (std::uint64_t k = 0; k < period; ++k) {
      engine.step();
      sliding.observe(engine);
    }
    steps += period;
    changes = engine.take_contact_changes();
    out.audit.contacts_made += changes.made;
    out.audit.contacts_broken += changes.broken;
    const auto tests = equilibrium::evaluate(
        equilibrium::observe(engine, changes, thresholds.min_contacts), thresholds);
    if (equilibrium::all_hold(tests)) {
      out.audit.relaxed = true;
      break;
    }
  }
  out.audit.relaxation_steps = steps;
  out.audit.sliding_contacts = sliding.seen.size();
  out.audit.sliding_contact_steps = sliding.contact_steps;

  const dem::EngineSnapshot final_snapshot = engine.snapshot();
  const StaticNetwork net(final_snapshot, ref.model);
  StaticState s = net.state();
  if (spec.polish) out.audit.polish = net.polish(s, ext_fx, ext_fy, tolerance);
  out.contacts = net.contacts();
  record_static(net, s, ext_fx, ext_fy, ref.bottom, out.bottom_fx, out.bottom_fy, out.contact_fn, out.contact_ft);
  compare_networks(ref, out, out.audit);
  return out;
}

}  // namespace gsr::response

namespace gsr::response {

std::vector<OverloadResult> run_overloads(const Reference& ref, const std::vector<OverloadTask>& tasks,
                                          unsigned threads, const std::function<void(std::size_t)>& done) {
  std::vector<OverloadResult> results(tasks.size());
  std::mutex lock;  // done() is called one at a time
  parallel_for(tasks.size(), threads, [&](std::size_t k) {
    results[k] = run_overload(ref, tasks[k].point, tasks[k].spec);
    const std::lock_guard<std::mutex> g(lock);
    if (done) done(k);
  });
  return results;
}

double linearity_difference(const Reference& ref, const OverloadResult& full, const OverloadResult& half) {
  double diff = 0.0, norm = 0.0;
  for (std::size_t b = 0; b < ref.bottom.size(); ++b) {
    const double dfx = full.bottom_fx[b] - ref.bottom_fx[b], dfy = full.bottom_fy[b] - ref.bottom_fy[b];
    const double hfx = half.bottom_fx[b] - ref.bottom_fx[b], hfy = half.bottom_fy[b] - ref.bottom_fy[b];
    diff += (dfx - 2.0 * hfx) * (dfx - 2.0 * hfx) + (dfy - 2.0 * hfy) * (dfy - 2.0 * hfy);
    norm += dfx * dfx + dfy * dfy;
  }
  return norm > 0.0 ? std::sqrt(diff / norm) : 0.0;
}

double response_difference(const Reference& ref, const OverloadResult& reference, const OverloadResult& other) {
  double diff = 0.0, norm = 0.0;
  for (std::size_t b = 0; b < ref.bottom.size(); ++b) {
    const double rx = reference.bottom_fx[b] - ref.bottom_fx[b], ry = reference.bottom_fy[b] - ref.bottom_fy[b];
    const double ox = other.bottom_fx[b] - ref.bottom_fx[b], oy = other.bottom_fy[b] - ref.bottom_fy[b];
    diff += (ox - rx) * (ox - rx) + (oy - ry) * (oy - ry);
    norm += rx * rx + ry * ry;
  }
  return norm > 0.0 ? std::sqrt(diff / norm) : 0.0;
}

std::vector<std::size_t> audited_load_points(std::size_t total, std::size_t count) {
  std::vector<std::size_t> points;
  for (std::size_t k = 0; k < count && k < total; ++k) points.push_back(k * total / count);
  return points;
}

}  // namespace gsr::response
