// Speed against accuracy of the engine's methods (docs/speed-accuracy.md).
//
// usage: speed_accuracy two-disc              the two-disc collision
//        speed_accuracy overload PACKING.h5   one overload of an equilibrated packing
// Both print CSV: scene,method,setting,error,cpu_seconds,evaluations,note
//
// two-disc: head-on (zeta 0.3; reference: the closed form, head_on_exact.hpp) and oblique
//   with spin and friction (zeta 0.3; reference: CVODE at rtol 1e-12). error = largest
//   velocity difference over the samples (every t_c / 10 up to 2 t_c), in units of the
//   approach speed u0 = 1. Gear4 and velocity Verlet (extrapolated velocity, "vv_extrapolated") at
//   dt = t_c / n, CVODE at several rtol (atol = rtol / 100). cpu = median of 5 timings.
//   Oblique only, the same schemes with the trapezoid tangential spring ("gear4-trapezoid",
//   "vv_extrapolated-trapezoid"; head-on has no tangential motion, so no spring to integrate).
// overload: F0 = 0.5 mean weights, vertical, on the first of two load points
//   (load_points.hpp). Reference: the static solve polished to 1e-12 weights. error =
//   |dF - dF_ref| / |dF_ref| over the bottom-force changes dF (both components). Dynamic
//   runs (Gear4, velocity Verlet half-step "vv_half"; one timing each) ramp F0 over the
//   same physical time as the workflow (10^4 of its steps) at every dt
//   and relax until the workflow's five tests hold, then are read unpolished and polished;
//   the static method unpolished (one back-substitution) and polished. The dynamic runs once
//   more with the trapezoid tangential spring ("gear4-trapezoid"; "vv_half-trapezoid" is
//   refused by the engine, its rows say so).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "formats/schemas.hpp"
#include "artifact/reader.hpp"
#include "artifact/types.hpp"
#include "core/error.hpp"
#include "crosscheck/head_on_exact.hpp"
#include "crosscheck/packing_cvode.hpp"
#include "crosscheck/two_disc_cvode.hpp"
#include "crosscheck/two_disc_engine.hpp"
#include "dem/retime.hpp"
#include "dem/timestep.hpp"
#include "formats/engine_artifact.hpp"
#include "response/load_points.hpp"
#include "response/overload.hpp"
#include "stage/tool_help.hpp"

namespace {

using namespace gsr;
using namespace gsr::crosscheck;

const int kSteps[] = {10, 20, 50, 100, 200};

// CPU seconds of one call of f: the median of 5 timings, each of as many calls as fill
// 20 ms (so that microsecond runs are timed reliably).
double cpu_seconds(const std::function<void()>& f) {
  std::vector<double> t;
  for (int rep = 0; rep < 5; ++rep) {
    long calls = 0;
    const std::clock_t start = std::clock();
    double elapsed = 0.0;
    do {
      f();
      ++calls;
      elapsed = double(std::clock() - start) / CLOCKS_PER_SEC;
    } while (elapsed < 0.02);
    t.push_back(elapsed / double(calls));
  }
  std::sort(t.begin(), t.end());
  return t[2];
}

void row(const std::string& scene, const std::string& method, const std::string& setting, double error,
         double cpu, double evaluations, const std::string& note = "") {
  std::printf("%s,%s,%s,%.6e,%.6e,%.0f,%s\n", scene.c_str(), method.c_str(), setting.c_str(), error, cpu,
              evaluations, note.c_str());
  std::fflush(stdout);
}

// ---- two discs ----

TwoDiscSetup collision(bool oblique) {
  TwoDiscSetup s;  // paper-like law, radii 0.5 and 0.625, touching at t = 0, u0 = 1
  s.contact.k_n = 1e4;
  s.contact.k_t = 0.5e4;
  s.contact.mu = 0.5;
  s.contact.zeta = 0.3;
  s.radius = {0.5, 0.625};
  if (oblique) {
    s.disc[0] = {2.0, 1.0, 0.0, 0.5, 0.3, 3.0};
    s.disc[1] = {3.125, 1.0, 0.0, -0.5, -0.2, -1.0};
  } else {
    s.disc[0] = {2.0, 1.0, 0.0, 0.6, 0.1, 0.0};
    s.disc[1] = {3.125, 1.0, 0.0, -0.4, 0.1, 0.0};
  }
  return s;
}

double max_velocity_difference(const std::vector<TrajectorySample>& a, const std::vector<TrajectorySample>& b) {
  double m = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
    for (std::size_t i = 0; i < 2; ++i)
      m = std::max({m, std::fabs(a[k].disc[i].vx - b[k].disc[i].vx), std::fabs(a[k].disc[i].vy - b[k].disc[i].vy)});
  return m;
}

int two_disc() {
  std::printf("scene,method,setting,error,cpu_seconds,evaluations,note\n");
  for (bool oblique : {false, true}) {
    const std::string scene = oblique ? "two-disc-oblique" : "two-disc-head-on";
    const TwoDiscSetup s = collision(oblique);
    const double t_c = dem::undamped_contact_time(s.contact.k_n, TwoDiscModel(s).reduced_mass());
    std::vector<double> times;
    for (int k = 0; k <= 20; ++k) times.push_back(k * t_c / 10.0);
    std::vector<TrajectorySample> ref;
    if (oblique) {
      CvodeSettings tight;
      tight.rtol = 1e-12;
      tight.atol = 1e-14;
      ref = integrate_cvode(s, times, tight).samples;
    } else {
      const HeadOnExact exact(s);
      for (double t : times) {
        TrajectorySample x;
        x.t = t;
        x.disc = exact.state(t);
        ref.push_back(x);
      }
    }
    for (dem::TangentialSpring spring : {dem::TangentialSpring::rectangle, dem::TangentialSpring::trapezoid}) {
      const bool trapezoid = spring == dem::TangentialSpring::trapezoid;
      if (trapezoid && !oblique) continue;
      TwoDiscSetup run_setup = s;
      run_setup.contact.tangential_spring = spring;
      for (dem::Scheme scheme : {dem::Scheme::gear4, dem::Scheme::velocity_verlet}) {
        // run_engine's Verlet is the engine's default variant, the extrapolated velocity.
        const std::string method = std::string(scheme == dem::Scheme::gear4 ? "gear4" : "vv_extrapolated") +
                                   (trapezoid ? "-trapezoid" : "");
        for (int n : kSteps) {
          // The sample times must be multiples of dt: every t_c / 10 is, for these n.
          try {
            EngineTrajectory tr = run_engine(run_setup, times, t_c / n, 16.0, scheme);
            const double cpu = cpu_seconds([&] { tr = run_engine(run_setup, times, t_c / n, 16.0, scheme); });
            row(scene, method, "t_c/" + std::to_string(n), max_velocity_difference(tr.samples, ref), cpu,
                double(tr.force_evaluations));
          } catch (const Error& e) {
            if (std::string(e.what()).find("stability limit") == std::string::npos) throw;
            row(scene, method, "t_c/" + std::to_string(n), NAN, NAN, NAN, "refused: above the stability limit");
          }
        }
      }
    }
    for (double rtol : {1e-4, 1e-6, 1e-8, 1e-10}) {
      CvodeSettings c;
      c.rtol = rtol;
      c.atol = rtol * 1e-2;
      CvodeTrajectory tr = integrate_cvode(s, times, c);
      const double cpu = cpu_seconds([&] { tr = integrate_cvode(s, times, c); });
      char setting[32];
      std::snprintf(setting, sizeof setting, "rtol=%.0e", rtol);
      row(scene, "cvode", setting, max_velocity_difference(tr.samples, ref), cpu, double(tr.counts.total_rhs()));
    }
  }
  return 0;
}

// ---- one overload ----

std::vector<double> response_of(const response::Reference& ref, const response::OverloadResult& r) {
  std::vector<double> d;
  for (std::size_t b = 0; b < ref.bottom.size(); ++b) {
    d.push_back(r.bottom_fx[b] - ref.bottom_fx[b]);
    d.push_back(r.bottom_fy[b] - ref.bottom_fy[b]);
  }
  return d;
}

// The reference re-expressed for another time step and integrator (it is at rest, so
// only dt and the scheme change).
response::Reference retimed_reference(const response::Reference& ref, double dt, dem::Scheme scheme,
                                      dem::TangentialSpring spring) {
  response::Reference r = ref;
  r.model.dt = dt;
  r.model.scheme = scheme;
  r.model.contact.tangential_spring = spring;
  r.model.verlet_velocity = dem::VerletVelocity::half_step;
  r.snapshot = dem::retimed(ref.snapshot, dt, scheme);
  return r;
}

int overload(const std::string& file) {
  const auto in = gsr::formats::open(file, artifact::kPackingType);
  const dem::EngineParams model = dem::read_engine_params(in);
  const dem::EngineSnapshot packing = dem::read_snapshot(in);
  const response::Reference ref = response::make_reference(packing, model, 1e-10);  // factorized
  const dem::ParticleState discs = dem::disc_properties(packing, model.density);
  const double m_min = dem::smallest_pair_mass(discs), m_max = dem::largest_pair_mass(discs);
  const response::LoadPoint point = response::choose_load_points(ref.snapshot, 2).front();
  response::OverloadSpec spec;
  spec.force = 0.5 * ref.mean_weight;
  spec.direction_deg = 0.0;

  response::OverloadSpec exact = spec;
  exact.method = "static";
  exact.polish_tolerance_over_weight = 1e-12;
  const std::vector<double> truth = response_of(ref, response::run_overload(ref, point, exact));

  std::printf("scene,method,setting,error,cpu_seconds,evaluations,note\n");
  const std::string scene = "overload";
  for (bool polish : {false, true}) {
    response::OverloadSpec s = spec;
    s.method = "static";
    s.polish = polish;
    response::OverloadResult r = response::run_overload(ref, point, s);
    const double cpu = cpu_seconds([&] { r = response::run_overload(ref, point, s); });
    row(scene, polish ? "static+polish" : "static", "one solve", relative_l2_difference(response_of(ref, r), truth),
        cpu, 1.0 + r.audit.polish.iterations, polish ? "" : "factorization excluded (once per packing)");
  }
  {
    response::StaticNetwork net = *ref.network;
    const double cpu = cpu_seconds([&] { net.factorize(net.state()); });
    row(scene, "static-factorization", "per packing", NAN, cpu, 1.0, "sparse LU of the reference stiffness");
  }

  const double t_c = dem::undamped_contact_time(model.contact.k_n, m_min);  // of the lightest pair
  for (const auto& [scheme, spring] : {std::pair{dem::Scheme::gear4, dem::TangentialSpring::rectangle},
                                       std::pair{dem::Scheme::velocity_verlet, dem::TangentialSpring::rectangle},
                                       std::pair{dem::Scheme::gear4, dem::TangentialSpring::trapezoid},
                                       std::pair{dem::Scheme::velocity_verlet, dem::TangentialSpring::trapezoid}}) {
    const std::string method = std::string(scheme == dem::Scheme::gear4 ? "gear4" : "vv_half") +
                               (spring == dem::TangentialSpring::trapezoid ? "-trapezoid" : "");
    for (int n : kSteps) {
      const double dt = t_c / n;
      const double limit =
          dem::stability_margin(model.contact, scheme, dem::VerletVelocity::half_step, m_min, m_max, dt).dt_max;
      if (dt > limit) {
        row(scene, method, "t_c/" + std::to_string(n), NAN, NAN, NAN, "refused: above the stability limit");
        row(scene, method + "+polish", "t_c/" + std::to_string(n), NAN, NAN, NAN, "refused: above the stability limit");
        continue;
      }
      // The reference is at rest (v_t = 0): its springs start either rule exactly.
      const response::Reference r_n = retimed_reference(ref, dt, scheme, spring);
      try {
        r_n.model.validate();
      } catch (const Error& e) {  // the trapezoid with the half-step velocity
        row(scene, method, "t_c/" + std::to_string(n), NAN, NAN, NAN, "refused: " + e.message());
        row(scene, method + "+polish", "t_c/" + std::to_string(n), NAN, NAN, NAN, "refused: " + e.message());
        continue;
      }
      response::OverloadSpec s = spec;
      // The same physical ramp (10^4 steps of t_c/50) and check period (100 steps of t_c/50).
      s.ramp_steps = static_cast<std::int64_t>(std::llround(10000.0 * model.dt / dt));
      s.equilibrium.check_every_steps = std::max<std::int64_t>(1, std::llround(100.0 * model.dt / dt));
      // A run that has not relaxed in 2000 t_c never will (measured: 20x longer changes nothing).
      s.equilibrium.max_steps = 2000 * n;
      for (bool polish : {false, true}) {
        s.polish = polish;
        const std::clock_t start = std::clock();
        const response::OverloadResult r = response::run_overload(r_n, point, s);
        const double cpu = double(std::clock() - start) / CLOCKS_PER_SEC;
        const auto& a = r.audit;
        std::string note = a.relaxed ? "" : "not relaxed; ";
        if (a.contacts_made + a.contacts_broken + a.sliding_contacts > 0)
          note += "contact events: made " + std::to_string(a.contacts_made) + " broken " +
                  std::to_string(a.contacts_broken) + " sliding " + std::to_string(a.sliding_contacts);
        row(scene, polish ? method + "+polish" : method, "t_c/" + std::to_string(n),
            relative_l2_difference(response_of(ref, r), truth), cpu,
            double(a.ramp_steps + a.relaxation_steps + a.polish.iterations), note);
      }
    }
  }
  return 0;
}

}  // namespace

const char* const kUsage = R"(speed_accuracy: error against CPU cost of the engine's methods (docs/speed-accuracy.md).

usage: speed_accuracy two-disc | speed_accuracy overload PACKING.h5
  two-disc   head-on and oblique two-disc collisions against their references
  overload   one overload of an equilibrated packing (packing.h5) by every method
Prints CSV on standard output: scene,method,setting,error,cpu_seconds,evaluations,note.
Writes no file. Example: speed_accuracy overload runs/ci/rain-like/s01/packing.h5
)";

int main(int argc, char** argv) {
  if (gsr::stage::answered_help_or_version(argc, argv, kUsage)) return 0;
  const std::string mode = argc > 1 ? argv[1] : "";
  try {
    if (mode == "two-disc" && argc == 2) return two_disc();
    if (mode == "overload" && argc == 3) return overload(argv[2]);
  } catch (const gsr::Error& e) {
    std::fprintf(stderr, "speed_accuracy: %s\n", e.what());
    return e.exit_code();
  }
  std::fprintf(stderr, "usage: speed_accuracy two-disc | speed_accuracy overload PACKING.h5\n");
  return 2;
}
