// The engine's Gear scheme against SUNDIALS CVODE on an overload of a small settled
// packing: F0 = 0.5 mean grain weights on a top grain, ramped over T_ramp, then held while
// the packing relaxes, on the fixed contact network of the polished reference state. The
// comparison is restricted to an event-free window: CVODE must report no contact opening,
// clipping, slip or closing (packing_cvode.hpp). Every measured number is printed.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "helpers.hpp"
#include "crosscheck/packing_cvode.hpp"
#include "crosscheck/packing_engine.hpp"
#include "crosscheck/packing_model.hpp"
#include "response/load_points.hpp"
#include "response/overload.hpp"

using namespace gsr;
using namespace gsr::crosscheck;

namespace {

constexpr double kRampOverTc = 100.0;   // ramp duration / t_c
constexpr double kWindowOverTc = 1000.0;  // ramp + 900 t_c of relaxation
constexpr double kSampleOverTc = 2.0;    // a multiple of t_c/50, t_c/100, t_c/200

struct Fixture {
  dem::EngineParams params;
  response::Reference ref;
  PackingLoad load;
  double t_c = 0.0;
  std::vector<double> times;
};

// 40 discs settled on a bottom line, as tests/response/test_overload.cpp does it with
// 150, polished to static equilibrium on its contact network.
const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    const dem::Packing p = dem::test::grid_packing(40, 10.0, 2.05, 2.2, 0.05, 11);
    x.params = dem::test::paper_params(p);
    dem::Engine e(p, x.params);
    for (int block = 0; block < 300 && !(block > 20 && e.kinetic_energy() < 1e-10 * e.total_weight()); ++block)
      e.run(2000);
    x.ref = response::make_reference(e.snapshot(), x.params, 1e-12);
    const response::LoadPoint point = response::choose_load_points(x.ref.snapshot, 2)[1];
    x.t_c = contact_time(x.ref.snapshot, x.params);
    x.load = {point.disc, 0.0, -0.5 * x.ref.mean_weight, kRampOverTc * x.t_c};
    for (double k = 0.0; k <= kWindowOverTc / kSampleOverTc + 0.5; k += 1.0) x.times.push_back(k * kSampleOverTc * x.t_c);
    std::printf("fixture: %zu discs (%zu fixed), %zu contacts, %zu candidate pairs; load on disc %u, F0 = %.4g "
                "(0.5 mean weights), t_c = %.4g, polish residual %.3g (tolerance %.3g), at cap %zu\n",
                x.ref.snapshot.radius.size(), x.ref.bottom.size(), x.ref.network->contacts().size(),
                x.ref.snapshot.pairs.size() - x.ref.network->contacts().size(), point.disc, 0.5 * x.ref.mean_weight,
                x.t_c, x.ref.polish.max_residual, x.ref.polish.tolerance, x.ref.polish.at_coulomb);
    return x;
  }();
  return f;
}

const PackingModel& model() {
  static const PackingModel m(fixture().ref.snapshot, fixture().params, fixture().load);
  return m;
}

// Runs are cached (std::map: references stay valid as runs are added).
const PackingCvodeRun& cvode(double rtol) {
  static std::map<double, PackingCvodeRun> cache;
  if (const auto it = cache.find(rtol); it != cache.end()) return it->second;
  PackingCvodeSettings s;
  s.rtol = rtol;
  s.solver = PackingLinearSolver::sparse;
  const PackingCvodeRun& run = cache.emplace(rtol, integrate_packing(model(), fixture().times, s)).first->second;
  std::printf("CVODE rtol %.0e: %zu samples, event %s, steps %ld, RHS %ld (+%ld Jacobian), Jacobians %ld, "
              "root evaluations %ld, error-test failures %ld, CPU %.3f s\n",
              rtol, run.samples.size(), run.event ? event_kind_name(run.event->site.kind) : "none", run.counts.steps,
              run.counts.rhs, run.counts.rhs_jacobian, run.counts.jacobians, run.counts.root_evals,
              run.counts.error_test_failures, run.counts.cpu_seconds);
  if (run.event)
    std::printf("  event at t = %.6g t_c on pair (%u, %u)\n", run.event->t / fixture().t_c, run.event->site.i,
                run.event->site.j);
  return run;
}

const PackingEngineRun& gear(int n) {
  static std::map<int, PackingEngineRun> cache;
  if (const auto it = cache.find(n); it != cache.end()) return it->second;
  const PackingEngineRun& run =
      cache.emplace(n, run_packing_engine(model(), fixture().ref.snapshot, fixture().t_c / n, dem::Scheme::gear4,
                                          fixture().times))
          .first->second;
  std::printf("Gear dt = t_c/%d: %llu steps, CPU %.3f s, made %llu broken %llu sliding contact-steps %llu\n", n,
              static_cast<unsigned long long>(run.steps), run.cpu_seconds,
              static_cast<unsigned long long>(run.contacts_made), static_cast<unsigned long long>(run.contacts_broken),
              static_cast<unsigned long long>(run.sliding_contact_steps));
  return run;
}

double max_displacement(const std::vector<PackingSample>& a) {
  double d = 0.0;
  for (const PackingSample& s : a)
    for (std::size_t k = 0; k < s.ux.size(); ++k) d = std::max(d, std::hypot(s.ux[k], s.uy[k]));
  return d;
}

// Bottom force changes from the first sample to the last, both components in one vector.
std::vector<double> bottom_response(const std::vector<PackingSample>& s) {
  std::vector<double> d;
  for (std::size_t b = 0; b < s.front().bottom_fx.size(); ++b) {
    d.push_back(s.back().bottom_fx[b] - s.front().bottom_fx[b]);
    d.push_back(s.back().bottom_fy[b] - s.front().bottom_fy[b]);
  }
  return d;
}

}  // namespace

TEST_CASE("Packing model: the polished reference is static and its forces are the engine's") {
  const Fixture& f = fixture();
  const PackingModel& m = model();
  const std::vector<double> y = m.initial_state();
  std::vector<double> dydt(m.state_size());
  m.rhs(0.0, y.data(), dydt.data());  // F(0) = 0: the reference without the load
  // Out-of-balance force m a (and torque / R as the polish measures it) of each mobile disc.
  double residual = 0.0, spring_rate = 0.0;
  for (std::size_t k = 0; k < m.mobile().size(); ++k) {
    const std::uint32_t d = m.mobile()[k];
    const double r = f.ref.snapshot.radius[d];
    residual = std::max({residual, m.mass(d) * std::hypot(dydt[6 * k + 3], dydt[6 * k + 4]),
                         0.5 * m.mass(d) * r * std::fabs(dydt[6 * k + 5])});
    CHECK(dydt[6 * k] == 0.0);  // at rest
    CHECK(dydt[6 * k + 1] == 0.0);
  }
  for (std::size_t c = 0; c < m.contacts().size(); ++c) spring_rate = std::max(spring_rate, std::fabs(dydt[m.xi_index(c)]));
  std::printf("reference state: largest out-of-balance force %.3e (%.3e mean weights), polish residual %.3e, "
              "tolerance %.3e; largest spring rate %.1e\n",
              residual, residual / f.ref.mean_weight, f.ref.polish.max_residual, f.ref.polish.tolerance, spring_rate);
  // The polish stopped below its tolerance (1e-12 mean weights, or its round-off floor
  // 16 k_n ulp(max |x|) if larger); the model's forces are the same law at the same state,
  // so they can differ from the polish's by rounding only: allow 1 % of the tolerance more.
  CHECK(residual <= 1.01 * f.ref.polish.tolerance);
  CHECK(spring_rate == 0.0);

  // Contact by contact against the engine at the same state (Engine::contact_forces).
  const dem::Engine e(f.ref.snapshot, f.params);
  const auto engine_forces = e.contact_forces();
  const PackingModel::Forces mf = m.contact_forces(y.data());
  REQUIRE(engine_forces.size() == m.contacts().size());
  double fn_max = 0.0, dfn = 0.0, dft = 0.0;
  for (std::size_t c = 0; c < m.contacts().size(); ++c) {
    REQUIRE(engine_forces[c].i == m.contacts()[c].i);
    REQUIRE(engine_forces[c].j == m.contacts()[c].j);
    fn_max = std::max(fn_max, mf.f_n[c]);
    dfn = std::max(dfn, std::fabs(engine_forces[c].f_n - mf.f_n[c]));
    dft = std::max(dft, std::fabs(engine_forces[c].f_t - mf.f_t[c]));
  }
  // And the summed forces on the bottom grains, as each side reports them at t = 0.
  const PackingSample cs = m.sample(0.0, y.data());
  const PackingSample es = run_packing_engine(m, f.ref.snapshot, f.t_c / 50, dem::Scheme::gear4, {0.0}).samples[0];
  double dbottom = 0.0, bottom_y = 0.0;
  for (std::size_t b = 0; b < cs.bottom_fx.size(); ++b) {
    dbottom = std::max({dbottom, std::fabs(cs.bottom_fx[b] - es.bottom_fx[b]), std::fabs(cs.bottom_fy[b] - es.bottom_fy[b])});
    bottom_y += cs.bottom_fy[b];
  }
  std::printf("model vs engine at the reference: |df_n| %.2e, |df_t| %.2e, bottom %.2e (largest f_n %.3e); "
              "bottom carries %.12f of the weight\n",
              dfn, dft, dbottom, fn_max, -bottom_y / e.total_weight());
  CHECK(dfn <= 1e-14 * fn_max);  // the same formula: rounding of one or two operations
  CHECK(dft <= 1e-14 * fn_max);
  CHECK(dbottom <= 1e-13 * fn_max);  // a sum over a few contacts
}

TEST_CASE("Packing overload: Gear against CVODE over the ramp and the relaxation, no event") {
  const Fixture& f = fixture();
  const PackingCvodeRun& ref = cvode(1e-9);
  REQUIRE_FALSE(ref.event.has_value());
  REQUIRE(ref.samples.size() == f.times.size());
  const double u_max = max_displacement(ref.samples);
  std::printf("window %.0f t_c (ramp %.0f t_c), %zu samples; largest displacement %.3e (%.3e R_min)\n",
              kWindowOverTc, kRampOverTc, f.times.size(), u_max, u_max / 0.5);

  // The order is measured from the paper's t_c/50 down (t_c/25 is within 5 % of the
  // engine's stability limit, 0.5 x the single-contact limit, dem/timestep.hpp).
  const int ns[3] = {50, 100, 200};
  double err[3], rest[3];
  for (int k = 0; k < 3; ++k) {
    const PackingEngineRun& g = gear(ns[k]);
    // The engine must see the same event-free window.
    CHECK(g.contacts_made == 0);
    CHECK(g.contacts_broken == 0);
    CHECK(g.sliding_contact_steps == 0);
    err[k] = max_position_difference(g.samples, ref.samples);
    // The cause: the same model with the engine's leading spring error put in (forces see
    // xi + (h/2) v_t, packing_model.hpp) integrated by CVODE. What Gear still differs from
    // it by is the rest of the engine's error.
    PackingModel lead = model();
    lead.set_spring_lead(0.5 * f.t_c / ns[k]);
    PackingCvodeSettings settings;
    settings.solver = PackingLinearSolver::sparse;
    settings.rtol = 1e-11;  // the remainder reaches 1e-11: below it the reference must be
    const PackingCvodeRun led = integrate_packing(lead, f.times, settings);
    REQUIRE_FALSE(led.event.has_value());
    rest[k] = max_position_difference(g.samples, led.samples);
    std::printf("Gear t_c/%d vs CVODE: max position difference %.3e (%.3e of the largest displacement); vs CVODE "
                "with the spring lead (h/2) v_t: %.3e\n",
                ns[k], err[k], err[k] / u_max, rest[k]);
  }
  const double p1 = std::log2(err[0] / err[1]), p2 = std::log2(err[1] / err[2]);
  const double q1 = std::log2(rest[0] / rest[1]), q2 = std::log2(rest[1] / rest[2]);
  std::printf("observed order: %.3f (t_c/50 -> t_c/100), %.3f (t_c/100 -> t_c/200); without the spring lead "
              "%.3f, %.3f\n",
              p1, p2, q1, q2);
  // Measured 0.998 and 0.999: first order, as the rectangle-rule spring update makes the
  // engine whenever contacts stick and slide relative to each other (docs/crosscheck.md),
  // not the third order of the Gear scheme itself. The margin allows for a change of the
  // fixture, not for another order.
  CHECK(p1 > 0.9);
  CHECK(p1 < 1.1);
  CHECK(p2 > 0.9);
  CHECK(p2 < 1.1);
  CHECK(err[0] < 1e-4 * u_max);  // measured 3.2e-5 at the paper's t_c/50
  // The spring lead is the whole first-order term: it leaves 0.3 % of the difference at
  // t_c/50, 0.08 % at t_c/200, and that rest is second order (measured 2.01, 2.00: the
  // rectangle rule's next term, ahead of the Gear scheme's third order).
  for (int k = 0; k < 3; ++k) CHECK(rest[k] < 1e-2 * err[k]);
  CHECK(q1 > 1.8);
  CHECK(q2 > 1.8);
}

TEST_CASE("Packing overload: bottom response of CVODE and Gear, and the sum rule") {
  const Fixture& f = fixture();
  const PackingCvodeRun& ref = cvode(1e-9);
  REQUIRE_FALSE(ref.event.has_value());
  const std::vector<double> dc = bottom_response(ref.samples);
  const double f0 = std::hypot(f.load.fx, f.load.fy);
  for (double t : {100.0, 200.0, 500.0, 1000.0}) {
    const PackingSample& s = ref.samples[static_cast<std::size_t>(std::lround(t / kSampleOverTc))];
    std::printf("residual motion at %4.0f t_c: sum m a = (%.3e, %.3e) F0\n", t, s.momentum_rate_x / f0,
                s.momentum_rate_y / f0);
  }
  // sum F_bottom = F_ext - W - sum m a: the summed change is F0 less the change of sum m a,
  // so the residual motion at the end of the window is the sum rule's tolerance.
  auto sum_rule = [&](const char* who, const std::vector<PackingSample>& s) {
    const std::vector<double> d = bottom_response(s);
    double sx = 0.0, sy = 0.0;
    for (std::size_t k = 0; k < d.size(); k += 2) {
      sx += d[k];
      sy += d[k + 1];
    }
    const double px = s.back().momentum_rate_x - s.front().momentum_rate_x;
    const double py = s.back().momentum_rate_y - s.front().momentum_rate_y;
    std::printf("%s: sum rule error (%.3e, %.3e) F0; change of sum m a (%.3e, %.3e) F0; identity left "
                "(%.1e, %.1e) F0\n",
                who, (sx - f.load.fx) / f0, (sy - f.load.fy) / f0, px / f0, py / f0, (sx - f.load.fx + px) / f0,
                (sy - f.load.fy + py) / f0);
    CHECK(std::fabs(sx - f.load.fx) <= 1.01 * std::fabs(px) + 1e-9 * f0);
    CHECK(std::fabs(sy - f.load.fy) <= 1.01 * std::fabs(py) + 1e-9 * f0);
    CHECK(std::hypot(px, py) < 3e-5 * f0);  // measured 8.7e-6 F0 after 900 t_c of relaxation
  };
  sum_rule("CVODE rtol 1e-9", ref.samples);
  for (int n : {50, 100, 200}) {
    const PackingEngineRun& g = gear(n);
    const double rel = relative_l2_difference(bottom_response(g.samples), dc);
    char who[64];
    std::snprintf(who, sizeof who, "Gear t_c/%d", n);
    std::printf("%s: bottom response vs CVODE %.3e (relative L2)\n", who, rel);
    sum_rule(who, g.samples);
    // Measured 4.1e-7, 2.1e-7, 1.0e-7: first order, as the trajectory (the residual motion
    // at the end carries the first-order phase error); tolerance 5x the t_c/50 value.
    CHECK(rel < 2e-6);
  }
}

TEST_CASE("Packing overload: CVODE's own convergence is far below Gear's error") {
  const PackingCvodeRun& reference = cvode(1e-11);
  const PackingCvodeRun& tight = cvode(1e-9);
  const PackingCvodeRun& loose = cvode(1e-6);
  REQUIRE_FALSE(reference.event.has_value());
  REQUIRE_FALSE(loose.event.has_value());
  auto report = [&](const char* what, const PackingCvodeRun& a) {
    const double d = max_position_difference(a.samples, reference.samples);
    const double r = relative_l2_difference(bottom_response(a.samples), bottom_response(reference.samples));
    std::printf("%s vs CVODE rtol 1e-11: max position difference %.3e, bottom response %.3e (relative L2)\n", what, d,
                r);
    return std::array<double, 2>{d, r};
  };
  const auto c9 = report("CVODE rtol 1e-9", tight);
  const auto c6 = report("CVODE rtol 1e-6", loose);
  const auto g50 = report("Gear t_c/50", {gear(50).samples, {}, {}});
  const auto g100 = report("Gear t_c/100", {gear(100).samples, {}, {}});
  // The reference of the other cases (rtol 1e-9) is 100x closer to converged than Gear's
  // best run is to it.
  CHECK(c9[0] < 1e-2 * g100[0]);
  CHECK(c9[1] < 1e-2 * g100[1]);
  // rtol 1e-6 is about as accurate as Gear at t_c/50..t_c/100 (measured 1.0e-8 against
  // 1.7e-8 and 8.7e-9): below Gear's error at the paper's dt.
  CHECK(c6[0] < g50[0]);
  CHECK(c6[1] < g50[1]);
}

TEST_CASE("Packing overload: the dense and the sparse (grouped difference-quotient) Jacobians agree") {
  const Fixture& f = fixture();
  // Over the ramp only: the dense solver costs O(N^3) per Jacobian.
  const std::vector<double> times(f.times.begin(), f.times.begin() + static_cast<long>(kRampOverTc / kSampleOverTc) + 1);
  PackingCvodeSettings s;
  s.solver = PackingLinearSolver::dense;
  const PackingCvodeRun dense = integrate_packing(model(), times, s);
  s.solver = PackingLinearSolver::sparse;
  const PackingCvodeRun sparse = integrate_packing(model(), times, s);
  REQUIRE_FALSE(dense.event.has_value());
  REQUIRE(dense.samples.size() == times.size());
  const double d = max_position_difference(dense.samples, sparse.samples);
  std::printf("ramp (%.0f t_c), rtol 1e-9: dense %ld steps, %ld RHS (+%ld Jacobian), %.3f s CPU; sparse %ld steps, "
              "%ld RHS (+%ld Jacobian), %.3f s CPU; max position difference %.3e\n",
              kRampOverTc, dense.counts.steps, dense.counts.rhs, dense.counts.rhs_jacobian, dense.counts.cpu_seconds,
              sparse.counts.steps, sparse.counts.rhs, sparse.counts.rhs_jacobian, sparse.counts.cpu_seconds, d);
  // Both are converged solutions of the same equations: they differ at CVODE's error level
  // (rtol 1e-9 vs 1e-11: 4e-12), far below Gear's.
  CHECK(d < 1e-2 * max_position_difference(gear(100).samples, cvode(1e-9).samples));
}
