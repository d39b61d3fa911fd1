// One overload of an equilibrated packing (Atman et al. 2005, "The response function"):
// an extra force F0 on one top grain, and the forces on the bottom grains once the
// packing is static again, with the audit that tells whether the response is linear.
//
// dynamic (the paper's method): from the static reference state, F0 is ramped linearly
//   over ramp_steps and the engine runs until the five equilibrium tests hold again (the
//   weight test including F0); then the static polish (static_network.hpp) removes the
//   out-of-balance forces the tests allow.
// static: one linear solve K u = F0 on the reference state's contact network, then the
//   same polish (geometric nonlinearity) with every contact's regime (stick, slide) kept:
//   no dynamics, so no audit of the path; a contact the sticking solution brings past the
//   Coulomb cap excludes the overload (new_at_coulomb).
// static-sliding: the same, and then such contacts slide: the polish runs on with free
//   regimes (a sticking contact beyond the cap slides at it), and they are recorded as
//   sliding contacts, which do not exclude (as in the dynamic method; a one-step return to
//   the cap, not the path's gradual slip). Where the network cannot hold with them sliding
//   (no convergence, or a grain left free), the sticking answer stays, excluded.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/workflow.hpp"
#include "dem/engine.hpp"
#include "response/load_points.hpp"
#include "response/static_network.hpp"

namespace gsr::response {

// The reference state every overload starts from: the packing polished to static
// equilibrium, and the forces on the bottom grains there.
struct Reference {
  dem::EngineParams model;
  dem::EngineSnapshot snapshot;  // at rest, polished
  PolishResult polish;
  std::vector<std::uint32_t> bottom;  // fixed discs, ascending
  std::vector<double> bottom_fx, bottom_fy;
  std::vector<double> contact_fn, contact_ft;    // per contact of network->contacts()
  double mean_weight = 0.0;  // <m> g of the mobile grains
  // The reference network with its stiffness factorized once (the static method's solves).
  std::shared_ptr<const StaticNetwork> network;
};

// Polishes an equilibrated snapshot. Throws gsr::Error::input if the polish does not
// converge or changes the contact network (the packing was not in equilibrium).
Reference make_reference(const dem::EngineSnapshot& packing, const dem::EngineParams& model,
                         double polish_tolerance_over_weight);

// The linearity check of a response: its designated load point at F0 and at F0/2.
struct LinearityCheck {
  std::uint32_t load_point = 0;
  double relative_difference = 0.0;  // linearity_difference()
  double tolerance = 0.0;
  bool holds() const { return relative_difference <= tolerance; }
};

struct OverloadSpec {
  std::string method = "dynamic";  // "dynamic", "static" or "static-sliding"
  double force = 0.0;              // F0 (force units)
  double direction_deg = 0.0;      // from the vertical, positive towards +x; F0 (sin, -cos)
  std::int64_t ramp_steps = 10'000;
  EquilibriumParams equilibrium;   // when the dynamic relaxation stops
  double polish_tolerance_over_weight = 1e-10;
  // false: the response as the method leaves it, unpolished (the speed-vs-accuracy
  // study, bench/speed_accuracy.cpp); audit.polish then stays empty, so not linear().
  bool polish = true;
};

struct Audit {
  std::uint64_t contacts_made = 0, contacts_broken = 0;  // during ramp and relaxation
  std::uint64_t sliding_contacts = 0;      // distinct contacts that slid at some step
  std::uint64_t sliding_contact_steps = 0; // sum over steps of the sliding contacts
  std::uint64_t ramp_steps = 0, relaxation_steps = 0;
  bool relaxed = true;                     // equilibrium tests held within max_steps
  // Net change of the network between the reference and the final state (a contact made
  // and broken again during the run is in the counts above, not here), and the largest
  // normal force such a contact carries on the side where it exists.
  std::uint64_t network_gained = 0, network_lost = 0;
  double largest_changed_force = 0.0;
  PolishResult polish;
  bool linearity_failed = false;           // F0 vs F0/2 disagree (checked on one load point)
  std::uint64_t new_at_coulomb = 0;        // static method: contacts brought to the cap
  bool linear() const { return contacts_made == 0 && contacts_broken == 0 && relaxed && polish.converged &&
                               polish.network_intact() && !linearity_failed && new_at_coulomb == 0; }
  std::string reasons() const;             // "" when linear, else why not
};

struct OverloadResult {
  LoadPoint point;
  double force_x = 0.0, force_y = 0.0;     // the applied F0 vector
  std::vector<double> bottom_fx, bottom_fy;  // after, same order as Reference::bottom
  Audit audit;
  // Network of the final state with its forces (kept for the figure-7 load point).
  std::vector<StaticNetwork::Contact> contacts;
  std::vector<double> contact_fn, contact_ft;
};

// Reads ref only: overloads of one reference may run in parallel threads.
OverloadResult run_overload(const Reference& ref, const LoadPoint& point, const OverloadSpec& spec);

}  // namespace gsr::response

namespace gsr::response {

// One overload to run: a load point and the force of its spec.
struct OverloadTask {
  LoadPoint point;
  OverloadSpec spec;
};

// Runs the tasks on `threads` threads (each task reads ref only); results in task order,
// so the output does not depend on the thread count. done(k) is called (serialised) as
// task k finishes. The first exception of a task is rethrown after all threads stop.
std::vector<OverloadResult> run_overloads(const Reference& ref, const std::vector<OverloadTask>& tasks,
                                          unsigned threads, const std::function<void(std::size_t)>& done = {});

// The linearity check: |d(F0) - 2 d(F0/2)| / |d(F0)| over the bottom force changes d
// (both components, Euclidean norms).
double linearity_difference(const Reference& ref, const OverloadResult& full, const OverloadResult& half);

// |d(other) - d(reference)| / |d(reference)| over the bottom force changes d (both
// components, Euclidean norms): how far two methods' responses to one load point differ.
double response_difference(const Reference& ref, const OverloadResult& reference, const OverloadResult& other);

// The load points a dynamic audit runs: `count` indices spread evenly over 0 .. total - 1.
std::vector<std::size_t> audited_load_points(std::size_t total, std::size_t count);

}  // namespace gsr::response
