// Overloads of a small settled packing: sum rules on the raw response, static and
// dynamic methods against each other, linearity, load-point choice, thread independence.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "helpers.hpp"
#include "core/error.hpp"
#include "response/overload.hpp"

using namespace gsr;
using namespace gsr::response;

namespace {

struct Fixture {
  dem::EngineParams params;
  Reference ref;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    const dem::Packing p = dem::test::grid_packing(150, 20.0, 2.05, 2.2, 0.05, 5);
    x.params = dem::test::paper_params(p);
    dem::Engine e(p, x.params);
    for (int block = 0; block < 300 && !(block > 20 && e.kinetic_energy() < 1e-10 * e.total_weight()); ++block)
      e.run(2000);
    x.ref = make_reference(e.snapshot(), x.params, 1e-12);
    return x;
  }();
  return f;
}

OverloadSpec spec(const std::string& method, double f0_weights, double angle) {
  OverloadSpec s;
  s.method = method;
  s.force = f0_weights * fixture().ref.mean_weight;
  s.direction_deg = angle;
  s.ramp_steps = 2000;
  s.equilibrium.check_every_steps = 100;
  s.equilibrium.max_steps = 2'000'000;
  s.polish_tolerance_over_weight = 1e-12;
  return s;
}

// Summed change of the bottom forces.
std::pair<double, double> summed_change(const OverloadResult& r) {
  double sx = 0.0, sy = 0.0;
  for (std::size_t b = 0; b < fixture().ref.bottom.size(); ++b) {
    sx += r.bottom_fx[b] - fixture().ref.bottom_fx[b];
    sy += r.bottom_fy[b] - fixture().ref.bottom_fy[b];
  }
  return {sx, sy};
}

}  // namespace

TEST_CASE("Load points: surface grains spread across the width, offsets wrap to the nearest image") {
  const auto& ref = fixture().ref;
  const auto points = choose_load_points(ref.snapshot, 4);
  REQUIRE(points.size() == 4);
  for (const LoadPoint& p : points) {
    CHECK_FALSE(ref.snapshot.fixed[p.disc]);
    // No grain's top is higher above the target x than the chosen one's.
    CHECK(surface_grain_at(ref.snapshot, p.target_x) == p.disc);
    CHECK(std::fabs(periodic_offset(p.x, p.target_x, ref.snapshot.width)) < ref.snapshot.radius[p.disc]);
  }
  CHECK(periodic_offset(0.5, 9.5, 10.0) == 1.0);
  CHECK(periodic_offset(9.5, 0.5, 10.0) == -1.0);
  CHECK(periodic_offset(5.0, 0.0, 10.0) == -5.0);
  CHECK_THROWS_AS(choose_load_points(ref.snapshot, 400), gsr::Error);
}

TEST_CASE("Sum rules: the summed change of the bottom forces is F0, both components, both methods") {
  const auto& ref = fixture().ref;
  const auto point = choose_load_points(ref.snapshot, 2)[0];
  for (const std::string method : {"static", "dynamic"})
    for (double angle : {0.0, 45.0, -30.0}) {
      const OverloadResult r = run_overload(ref, point, spec(method, 2.0, angle));
      const auto [sx, sy] = summed_change(r);
      const double f0 = std::hypot(r.force_x, r.force_y);
      MESSAGE(method << " " << angle << " deg: sum rule error x " << (sx - r.force_x) / f0 << ", y "
                     << (sy - r.force_y) / f0 << "; made " << r.audit.contacts_made << ", broken "
                     << r.audit.contacts_broken << ", sliding " << r.audit.sliding_contacts << ", steps "
                     << r.audit.ramp_steps + r.audit.relaxation_steps);
      CHECK(r.audit.polish.converged);
      CHECK(std::fabs(sx - r.force_x) < 1e-9 * f0);
      CHECK(std::fabs(sy - r.force_y) < 1e-9 * f0);
    }
}

TEST_CASE("Static and dynamic responses agree when the dynamic overload stays linear") {
  const auto& ref = fixture().ref;
  const auto point = choose_load_points(ref.snapshot, 2)[1];
  const OverloadResult s = run_overload(ref, point, spec("static", 0.5, 0.0));
  const OverloadResult d = run_overload(ref, point, spec("dynamic", 0.5, 0.0));
  REQUIRE(d.audit.linear());
  double diff = 0.0, norm = 0.0;
  for (std::size_t b = 0; b < ref.bottom.size(); ++b) {
    const double sx = s.bottom_fx[b] - ref.bottom_fx[b], sy = s.bottom_fy[b] - ref.bottom_fy[b];
    diff += std::pow(d.bottom_fx[b] - s.bottom_fx[b], 2) + std::pow(d.bottom_fy[b] - s.bottom_fy[b], 2);
    norm += sx * sx + sy * sy;
  }
  const double rel = std::sqrt(diff / norm);
  MESSAGE("dynamic vs static bottom response: " << rel << " (relative L2), sliding contacts "
                                                << d.audit.sliding_contacts);
  // Without sliding the two methods reach the same static state of the same network; they
  // differ only by the spring path (rectangle rule along the dynamic path).
  if (d.audit.sliding_contacts == 0) CHECK(rel < 1e-3);
  else CHECK(rel < 0.2);
}

TEST_CASE("The static response is linear in F0 while every contact sticks; a contact at the cap flags it") {
  const auto& ref = fixture().ref;
  const auto point = choose_load_points(ref.snapshot, 2)[1];
  // F0 = 0.5 weights (the workflow default), vertical: the sticking network holds here.
  const OverloadResult full = run_overload(ref, point, spec("static", 0.5, 0.0));
  const OverloadResult half = run_overload(ref, point, spec("static", 0.25, 0.0));
  const double d = linearity_difference(ref, full, half);
  MESSAGE("static, F0 = 0.5 weights: |d(F0) - 2 d(F0/2)| / |d(F0)| = " << d << ", contacts brought to the cap "
                                                                     << full.audit.new_at_coulomb);
  REQUIRE(full.audit.new_at_coulomb == 0);
  CHECK(full.audit.linear());
  CHECK(d < 1e-3);
  CHECK(d > 0.0);  // the geometry does change a little
  // F0 = 2 weights at 45 degrees pushes contacts of this small packing past the Coulomb
  // cap: the static method cannot follow sliding and must say so.
  const OverloadResult strong = run_overload(ref, point, spec("static", 2.0, 45.0));
  MESSAGE("static, F0 = 2 weights: contacts brought to the cap " << strong.audit.new_at_coulomb);
  if (strong.audit.new_at_coulomb > 0) CHECK_FALSE(strong.audit.linear());
}

TEST_CASE("static-sliding lets the contacts past the cap slide, records them, and meets the dynamic response") {
  const auto& ref = fixture().ref;
  const auto point = choose_load_points(ref.snapshot, 2)[1];
  // Where every contact sticks the two static methods are one and the same.
  const OverloadResult stick = run_overload(ref, point, spec("static", 0.5, 0.0));
  const OverloadResult stick2 = run_overload(ref, point, spec("static-sliding", 0.5, 0.0));
  REQUIRE(stick.audit.new_at_coulomb == 0);
  CHECK(stick2.bottom_fx == stick.bottom_fx);
  CHECK(stick2.bottom_fy == stick.bottom_fy);
  CHECK(stick2.audit.sliding_contacts == 0);
  // At 45 degrees the sticking solution passes the cap at some load point and F0 (static
  // excludes it); static-sliding then converges to a state with those contacts at the cap.
  std::size_t cases = 0;
  for (const auto& p : choose_load_points(ref.snapshot, 2))
    for (double f0 : {0.5, 1.0}) {
      const OverloadResult sticking = run_overload(ref, p, spec("static", f0, 45.0));
      if (sticking.audit.new_at_coulomb == 0) continue;
      const OverloadResult sliding = run_overload(ref, p, spec("static-sliding", f0, 45.0));
      const OverloadResult dynamic = run_overload(ref, p, spec("dynamic", f0, 45.0));
      MESSAGE("grain " << p.disc << ", F0 = " << f0 << " weights, 45 deg: past the cap " << sticking.audit.new_at_coulomb
              << "; static-sliding: converged " << sliding.audit.polish.converged << ", sliding "
              << sliding.audit.sliding_contacts << ", still past the cap " << sliding.audit.new_at_coulomb << "; dynamic: sliding " << dynamic.audit.sliding_contacts << ", made "
              << dynamic.audit.contacts_made << ", broken " << dynamic.audit.contacts_broken);
      CHECK_FALSE(sticking.audit.linear());
      if (sliding.audit.new_at_coulomb > 0) {  // the network does not hold with them sliding:
        CHECK_FALSE(sliding.audit.linear());   // the sticking answer, excluded
        CHECK(sliding.bottom_fx == sticking.bottom_fx);
        continue;
      }
      ++cases;
      CHECK(sliding.audit.new_at_coulomb == 0);
      CHECK(sliding.audit.sliding_contacts > 0);
      CHECK(sliding.audit.polish.at_coulomb >= sliding.audit.sliding_contacts);
      const auto [sx, sy] = summed_change(sliding);
      CHECK(std::fabs(sx - sliding.force_x) < 1e-8 * std::fabs(sliding.force_x));
      CHECK(std::fabs(sy - sliding.force_y) < 1e-8 * std::fabs(sliding.force_y));
      // A step to the cap is not the path's gradual slip, but where the dynamic overload
      // made and broke no contact it is closer to the dynamic answer than the sticking one.
      if (dynamic.audit.contacts_made == 0 && dynamic.audit.contacts_broken == 0) {
        const double to_sliding = response_difference(ref, dynamic, sliding);
        const double to_sticking = response_difference(ref, dynamic, sticking);
        MESSAGE("  dynamic vs static-sliding " << to_sliding << ", vs static (sticking) " << to_sticking);
        CHECK(to_sliding < to_sticking);
      }
    }
  CHECK(cases > 0);
}

TEST_CASE("Overloads give the same bits on 1 and 2 threads") {
  const auto& ref = fixture().ref;
  std::vector<OverloadTask> tasks;
  for (const auto& p : choose_load_points(ref.snapshot, 3)) tasks.push_back({p, spec("dynamic", 1.0, 45.0)});
  const auto one = run_overloads(ref, tasks, 1);
  const auto two = run_overloads(ref, tasks, 2);
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    CHECK(dem::test::same_bits(one[k].bottom_fx, two[k].bottom_fx));
    CHECK(dem::test::same_bits(one[k].bottom_fy, two[k].bottom_fy));
  }
}
