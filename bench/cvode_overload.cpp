// cvode_overload: accuracy and cost of the engine's schemes against CVODE on one overload
// of a ci-workflow packing (lib/crosscheck/packing_*.hpp). The packing is polished to
// static equilibrium as the overload stage does (response::make_reference), F0 (0.5 mean
// grain weights by default, vertical) is ramped over --ramp t_c on the chosen load point and
// held until --window t_c. One CSV row per method setting: gear4 and velocity Verlet at
// dt = t_c/n, each with the rectangle (default) and the trapezoid tangential spring
// ("gear4-trapezoid", "velocity_verlet-trapezoid"), CVODE (BDF, KLU on the grouped
// difference-quotient Jacobian) at rtol 1e-4 .. 1e-12.
// Errors are against the tightest CVODE run: the relative L2 norm of the bottom force
// changes at the end time, and the largest displacement difference over all samples.
//
//   cvode_overload --packing runs/ci/rain-like/s01/packing.h5 [--load-point 0] [--load-points 2]
//                  [--force 0.5] [--ramp 100] [--window 1000] [--sample 2] [--repeats 3]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "formats/schemas.hpp"
#include "artifact/types.hpp"
#include "core/error.hpp"
#include "crosscheck/packing_cvode.hpp"
#include "crosscheck/packing_engine.hpp"
#include "formats/engine_artifact.hpp"
#include "response/load_points.hpp"
#include "response/overload.hpp"
#include "stage/tool_help.hpp"

using namespace gsr;
using namespace gsr::crosscheck;

namespace {

struct Options {
  std::string packing;
  std::size_t load_point = 0, load_points = 2;
  double force = 0.5, ramp = 100.0, window = 1000.0, sample = 2.0;  // F0 / mean weight; times / t_c
  int repeats = 3;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (k + 1 >= argc) throw Error::input("option needs a value", {"", a, "", "--option VALUE"});
    const std::string v = argv[++k];
    if (a == "--packing") o.packing = v;
    else if (a == "--load-point") o.load_point = std::stoul(v);
    else if (a == "--load-points") o.load_points = std::stoul(v);
    else if (a == "--force") o.force = std::stod(v);
    else if (a == "--ramp") o.ramp = std::stod(v);
    else if (a == "--window") o.window = std::stod(v);
    else if (a == "--sample") o.sample = std::stod(v);
    else if (a == "--repeats") o.repeats = std::stoi(v);
    else throw Error::input("unknown option", {"", a, "", "--packing --load-point --load-points --force --ramp --window --sample --repeats"});
  }
  if (o.packing.empty()) throw Error::input("missing --packing", {"", "--packing", "", "a packing.h5"});
  if (o.load_point >= o.load_points)
    throw Error::input("load point index out of range", {"", "--load-point", std::to_string(o.load_point), "< --load-points"});
  if (!(o.ramp > 0.0) || !(o.window >= o.ramp) || !(o.sample > 0.0) || o.repeats < 1)
    throw Error::input("need 0 < ramp <= window, sample > 0, repeats >= 1", {"", "--ramp/--window/--sample/--repeats"});
  return o;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Relative L2 difference of the bottom force changes (first sample -> sample `last`).
// Not relative_l2_difference (packing_cvode.hpp): that one adds the x and y terms of a
// disc to the sums one at a time, this one adds their sum, which rounds differently; kept
// so that the CSV stays what it was.
double response_difference(const std::vector<PackingSample>& a, const std::vector<PackingSample>& ref, std::size_t last) {
  double diff = 0.0, norm = 0.0;
  for (std::size_t b = 0; b < ref[0].bottom_fx.size(); ++b) {
    const double rx = ref[last].bottom_fx[b] - ref[0].bottom_fx[b], ry = ref[last].bottom_fy[b] - ref[0].bottom_fy[b];
    const double ax = a[last].bottom_fx[b] - a[0].bottom_fx[b], ay = a[last].bottom_fy[b] - a[0].bottom_fy[b];
    diff += (ax - rx) * (ax - rx) + (ay - ry) * (ay - ry);
    norm += rx * rx + ry * ry;
  }
  return std::sqrt(diff / norm);
}

struct Row {
  std::string method, setting, event = "none", status = "ok";
  std::vector<PackingSample> samples;
  double cpu = 0.0;
  long evaluations = 0, steps = 0, jacobians = 0;
};

}  // namespace

const char* const kUsage = R"(cvode_overload: accuracy and cost of Gear and velocity Verlet against CVODE on one
overload of a packing (docs/crosscheck.md).

usage: cvode_overload --packing FILE [--load-point 0] [--load-points 2] [--force 0.5]
                      [--ramp 100] [--window 1000] [--sample 2] [--repeats 3]
  --packing     an equilibrated packing.h5 (a ci one takes about a minute)
  --force       F0 in mean grain weights; --ramp, --window in contact times t_c
Prints one CSV row per method setting on standard output; writes no file.
Example: cvode_overload --packing runs/ci/rain-like/s01/packing.h5
)";

int main(int argc, char** argv) {
  if (gsr::stage::answered_help_or_version(argc, argv, kUsage)) return 0;
  try {
    const Options o = parse(argc, argv);
    const auto packing = gsr::formats::open(o.packing, artifact::kPackingType);
    const dem::EngineParams params = dem::read_engine_params(packing);
    const dem::EngineSnapshot snapshot = dem::read_snapshot(packing);
    const response::Reference ref = response::make_reference(snapshot, params, 1e-10);  // as stages/overload.cpp
    const response::LoadPoint point = response::choose_load_points(ref.snapshot, o.load_points)[o.load_point];
    const double t_c = contact_time(ref.snapshot, params);
    const PackingLoad load{point.disc, 0.0, -o.force * ref.mean_weight, o.ramp * t_c};
    const PackingModel model(ref.snapshot, params, load);
    std::vector<double> times;
    for (double k = 0.0; k * o.sample <= o.window + 1e-9; k += 1.0) times.push_back(k * o.sample * t_c);
    std::fprintf(stderr,
                 "%s: %zu discs (%zu mobile), %zu contacts, %zu candidates; load point %zu = disc %u, F0 = %g mean "
                 "weights; t_c = %.6g; ramp %g t_c, window %g t_c, %zu samples; median of %d\n",
                 o.packing.c_str(), ref.snapshot.radius.size(), model.mobile().size(), model.contacts().size(),
                 model.candidates().size(), o.load_point, point.disc, o.force, t_c, o.ramp, o.window, times.size(),
                 o.repeats);

    std::vector<Row> rows;
    const auto rect = dem::TangentialSpring::rectangle, trap = dem::TangentialSpring::trapezoid;
    struct EngineMethod {
      dem::Scheme scheme;
      dem::TangentialSpring spring;
      const char* name;
    };
    for (const auto& [scheme, spring, name] :
         {EngineMethod{dem::Scheme::gear4, rect, "gear4"}, EngineMethod{dem::Scheme::velocity_verlet, rect, "velocity_verlet"},
          EngineMethod{dem::Scheme::gear4, trap, "gear4-trapezoid"},
          EngineMethod{dem::Scheme::velocity_verlet, trap, "velocity_verlet-trapezoid"}})
      for (int n : {10, 20, 50, 100, 200}) {
        Row r;
        r.method = name;
        r.setting = "dt=t_c/" + std::to_string(n);
        std::vector<double> cpu;
        try {
          for (int rep = 0; rep < o.repeats; ++rep) {
            const PackingEngineRun run = run_packing_engine(model, ref.snapshot, t_c / n, scheme, times, spring);
            cpu.push_back(run.cpu_seconds);
            r.samples = run.samples;
            r.evaluations = static_cast<long>(run.force_evaluations);
            r.steps = static_cast<long>(run.steps);
            if (run.contacts_made || run.contacts_broken || run.sliding_contact_steps)
              r.event = "made " + std::to_string(run.contacts_made) + " broken " + std::to_string(run.contacts_broken) +
                        " sliding-steps " + std::to_string(run.sliding_contact_steps);
          }
          r.cpu = median(cpu);
        } catch (const Error& e) {
          r.status = "refused: " + e.message() + " (" + e.context().key + ")";
        }
        rows.push_back(std::move(r));
        std::fprintf(stderr, "%s %s done\n", name, rows.back().setting.c_str());
      }
    // 1e-12 is the reference: the bottom response magnifies position errors by about
    // k_n / F0 (1e4 here), so 1e-10 alone is not tight enough for Gear at t_c/200.
    const double rtols[5] = {1e-4, 1e-6, 1e-8, 1e-10, 1e-12};
    for (double rtol : rtols) {
      Row r;
      r.method = "cvode";
      char s[32];
      std::snprintf(s, sizeof s, "rtol=%.0e", rtol);
      r.setting = s;
      PackingCvodeSettings settings;
      settings.rtol = rtol;
      settings.solver = PackingLinearSolver::sparse;
      std::vector<double> cpu;
      for (int rep = 0; rep < o.repeats; ++rep) {
        const PackingCvodeRun run = integrate_packing(model, times, settings);
        cpu.push_back(run.counts.cpu_seconds);
        r.samples = run.samples;
        r.evaluations = run.counts.total_rhs();
        r.steps = run.counts.steps;
        r.jacobians = run.counts.jacobians;
        if (run.event) {
          char e[96];
          std::snprintf(e, sizeof e, "%s (%u %u) at %.4g t_c", event_kind_name(run.event->site.kind), run.event->site.i,
                        run.event->site.j, run.event->t / t_c);
          r.event = e;
        }
      }
      r.cpu = median(cpu);
      rows.push_back(std::move(r));
      std::fprintf(stderr, "cvode %s done\n", s);
    }

    // Against the tightest CVODE run, over the samples every run has (all of them unless an
    // event stopped one).
    const Row& best = rows.back();
    std::printf("method,setting,response_error,max_position_error,cpu_s,evaluations,steps,jacobians,event,status\n");
    for (const Row& r : rows) {
      std::string resp = "", pos = "";
      if (r.status == "ok" && &r != &best) {
        const std::size_t common = std::min(r.samples.size(), best.samples.size());
        char b[64];
        std::snprintf(b, sizeof b, "%.3e", response_difference(r.samples, best.samples, common - 1));
        resp = b;
        std::snprintf(b, sizeof b, "%.3e", max_position_difference(r.samples, best.samples));
        pos = b;
      } else if (&r == &best) {
        resp = pos = "reference";
      }
      std::printf("%s,%s,%s,%s,%.4f,%ld,%ld,%ld,%s,%s\n", r.method.c_str(), r.setting.c_str(), resp.c_str(), pos.c_str(),
                  r.cpu, r.evaluations, r.steps, r.jacobians, r.event.c_str(), r.status.c_str());
    }
    double u_max = 0.0;
    for (const PackingSample& s : best.samples)
      for (std::size_t k = 0; k < s.ux.size(); ++k) u_max = std::max(u_max, std::hypot(s.ux[k], s.uy[k]));
    const PackingSample& end = best.samples.back();
    std::fprintf(stderr, "reference: largest displacement %.4e; residual motion at the end sum m a = (%.3e, %.3e) F0\n",
                 u_max, end.momentum_rate_x / (o.force * ref.mean_weight), end.momentum_rate_y / (o.force * ref.mean_weight));
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "cvode_overload: %s [%s %s %s]\n", e.message().c_str(), e.context().key.c_str(),
                 e.context().value.c_str(), e.context().expected.c_str());
    return e.exit_code();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cvode_overload: %s\n", e.what());
    return 1;
  }
}
