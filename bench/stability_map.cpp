// The stability map of the engine's integrators: the derived limit (w dt)_max of
// a damped linear contact against its damping ratio, and where a real packing blows up as
// dt grows.
//
// usage: stability_map limits                       CSV: zeta, Gear, VV extrapolated, VV half-step
//        stability_map packing FILE [STEPS [ZETAS]] CSV: measured blow-up per scheme and zeta
//                                                   (ZETAS: comma list, default 0 .. 1.5)
//
// The packing mode takes an equilibrated packing artifact (packing.h5), sets every pair's
// damping ratio to zeta, gives every mobile grain a small random velocity (so that every
// mode is excited, 1e-3 sqrt(g <r>)), and runs STEPS steps (default 20000) at
// dt = f * dt_max, where dt_max is the limit the engine itself enforces for that model
// (timestep.hpp: the binding mode of the lightest pair, normal or tangential). The
// engine's refusal is bypassed (a retimed snapshot, dem/retime.hpp, restored with
// Engine::TimeStepCheck::bypass). The damping ratio reaches every pair because the engine
// recomputes the pairs' coefficients from the params. A run is "unstable" when the engine's blow-up
// guard stops it or the kinetic energy grows 100-fold (an unstable mode grows from the
// perturbation and saturates in contact rearrangements at ~1e-4 <m> g <d> per grain, so a
// larger factor misses it; stable runs keep or lose their initial energy); f at the threshold is bisected to
// 0.5 %. f < 1 would mean the refusal lets an unstable dt through.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "formats/schemas.hpp"
#include "artifact/reader.hpp"
#include "artifact/types.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "dem/engine.hpp"
#include "dem/retime.hpp"
#include "dem/timestep.hpp"
#include "formats/engine_artifact.hpp"
#include "stage/tool_help.hpp"

namespace {

using namespace gsr::dem;

const char* scheme_name(Scheme s, VerletVelocity v) {
  if (s == Scheme::gear4) return "gear4";
  return v == VerletVelocity::half_step ? "vv_half" : "vv_extrapolated";
}

int print_limits() {
  std::printf("zeta,gear4,vv_extrapolated,vv_half\n");
  for (int k = 0; k <= 60; ++k) {
    const double z = 0.05 * k;
    std::printf("%.2f,%.6f,%.6f,%.6f\n", z,
                stability_limit(Scheme::gear4, VerletVelocity::extrapolated, z),
                stability_limit(Scheme::velocity_verlet, VerletVelocity::extrapolated, z),
                stability_limit(Scheme::velocity_verlet, VerletVelocity::half_step, z));
  }
  return 0;
}

struct Trial {
  bool unstable = false;
  std::string how;  // "guard" or "energy" or ""
};

Trial run_trial(const EngineSnapshot& base, const EngineParams& model, double dt, std::size_t steps) {
  EngineParams p = model;
  p.dt = dt;
  Engine e(retimed(base, dt, p.scheme), p, Engine::TimeStepCheck::bypass);
  const double ke0 = e.kinetic_energy();
  try {
    for (std::size_t done = 0; done < steps; done += 100) {
      e.run(100);
      if (!(e.kinetic_energy() < 100.0 * ke0)) return {true, "energy"};
    }
  } catch (const gsr::Error& err) {
    if (std::string(err.what()).find("blow-up") == std::string::npos) throw;
    return {true, "guard"};
  }
  return {};
}

int measure_packing(const std::string& file, std::size_t steps, const std::vector<double>& zetas) {
  const auto in = gsr::formats::open(file, gsr::artifact::kPackingType);
  const EngineParams stored = read_engine_params(in);
  const EngineSnapshot packing = read_snapshot(in);
  const ParticleState masses = disc_properties(packing, stored.density);
  const double m_min = smallest_pair_mass(masses), m_max = largest_pair_mass(masses);
  double r_mean = 0.0;
  for (double r : packing.radius) r_mean += r;
  r_mean /= double(packing.radius.size());

  std::printf("packing,scheme,zeta,binding_mode,limit_omega_dt,dt_max,f_stable,f_unstable,how,steps,omega_n_dt_unstable\n");
  const std::pair<Scheme, VerletVelocity> schemes[] = {{Scheme::gear4, VerletVelocity::extrapolated},
                                                       {Scheme::velocity_verlet, VerletVelocity::half_step},
                                                       {Scheme::velocity_verlet, VerletVelocity::extrapolated}};
  for (const auto& [scheme, vv] : schemes) {
    for (double zeta : zetas) {
      EngineParams model = stored;
      model.scheme = scheme;
      model.verlet_velocity = vv;
      model.contact.damping = DampingModel::pair_ratio;
      model.contact.zeta = zeta;
      EngineSnapshot base = packing;
      // Small random velocities excite every mode (fixed seed: the map is reproducible).
      gsr::RandomStream rng(20051);
      const double v0 = 1e-3 * std::sqrt(stored.gravity * r_mean);
      for (std::size_t i = 0; i < base.radius.size(); ++i) {
        if (base.fixed[i]) continue;
        base.x[1][i] = rng.uniform(-v0, v0) * base.dt;
        base.y[1][i] = rng.uniform(-v0, v0) * base.dt;
      }
      const StabilityMargin m = stability_margin(model.contact, scheme, vv, m_min, m_max, 1.0);
      double lo = 0.5, hi = 3.0;  // in units of the engine's dt_max
      if (run_trial(base, model, lo * m.dt_max, steps).unstable) {
        std::printf("%s,%s,%.2f,%s,%.6f,%.6g,<%.3f,,,%zu\n", file.c_str(), scheme_name(scheme, vv), zeta,
                    m.tangential ? "tangential" : "normal", m.limit, m.dt_max, lo, steps);
        continue;
      }
      Trial at_hi = run_trial(base, model, hi * m.dt_max, steps);
      if (!at_hi.unstable) {
        std::printf("%s,%s,%.2f,%s,%.6f,%.6g,>%.3f,,,%zu\n", file.c_str(), scheme_name(scheme, vv), zeta,
                    m.tangential ? "tangential" : "normal", m.limit, m.dt_max, hi, steps);
        continue;
      }
      while (hi - lo > 0.005) {
        const double mid = 0.5 * (lo + hi);
        const Trial t = run_trial(base, model, mid * m.dt_max, steps);
        if (t.unstable) {
          hi = mid;
          at_hi = t;
        } else {
          lo = mid;
        }
      }
      // The same threshold as w_n dt of the lightest pair's normal mode, the map's x axis.
      const double omega_n = std::sqrt(model.contact.k_n / m_min);
      std::printf("%s,%s,%.2f,%s,%.6f,%.6g,%.4f,%.4f,%s,%zu,%.5f\n", file.c_str(), scheme_name(scheme, vv), zeta,
                  m.tangential ? "tangential" : "normal", m.limit, m.dt_max, lo, hi, at_hi.how.c_str(), steps,
                  omega_n * hi * m.dt_max);
      std::fflush(stdout);
    }
  }
  return 0;
}

}  // namespace

const char* const kUsage = R"(stability_map: the integrators' derived stability limits and where packings blow up
(docs/stability.md).

usage: stability_map limits | stability_map packing FILE [STEPS [ZETAS]]
  limits     CSV: damping ratio, limit of Gear, velocity Verlet (two velocity estimates)
  packing    CSV: measured blow-up per scheme and damping ratio of packing.h5 FILE;
             STEPS per run (default 20000), ZETAS a comma list (default 0 .. 1.5)
Prints CSV on standard output; writes no file.
Example: stability_map packing runs/ci/rain-like/s01/packing.h5 5000 0,1
)";

int main(int argc, char** argv) {
  if (gsr::stage::answered_help_or_version(argc, argv, kUsage)) return 0;
  const std::string mode = argc > 1 ? argv[1] : "";
  try {
    if (mode == "limits" && argc == 2) return print_limits();
    if (mode == "packing" && argc >= 3 && argc <= 5) {
      std::vector<double> zetas = {0.0, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.5, 0.75, 1.0, 1.5};
      if (argc == 5) {
        zetas.clear();
        std::stringstream list(argv[4]);
        for (std::string z; std::getline(list, z, ',');) zetas.push_back(std::strtod(z.c_str(), nullptr));
      }
      return measure_packing(argv[2], argc >= 4 ? std::strtoul(argv[3], nullptr, 10) : 20000, zetas);
    }
  } catch (const gsr::Error& e) {
    std::fprintf(stderr, "stability_map: %s\n", e.what());
    return e.exit_code();
  }
  std::fprintf(stderr, "usage: stability_map limits | stability_map packing FILE [STEPS [ZETAS]]\n");
  return 2;
}
