// One timed window of the engine, the counterpart of one LAMMPS window of
// /work/shared/bench/lammps/run_bench.sh (deck in.rl).
//
// usage: dem_window DATA_FILE PHASE NRUN [SCHEME]
//   PHASE fall0 : time steps 0..NRUN after loading an RL start (rl_N*_s1.data)
//         fall1 : run NRUN steps untimed, then time steps NRUN..2 NRUN
//         dense : time NRUN steps from a settled packing (settled_N*.data)
//   SCHEME gear (default, the engine's default integrator) | vv_half (velocity Verlet
//         with the half-step velocity, what LAMMPS fix nve/sphere does) | gear-trapezoid
//         (Gear with the trapezoid tangential spring, an option of the engine's law)
// Law and parameters: lammps_deck_params(packing) (k_n, k_t, gamma_n, dt = t_c/50,
// ContactCoefficients::lammps_hooke_history), skin 0.2 (run_bench.sh's SKIN default).
// Prints: gsr_ns_per_particle_step N=<mobile> phase=<phase> value=<ns>
// with ns = wall time of the timed window / (mobile grains * NRUN), and on stderr a
// diagnostic line ending in digest=<FNV-1a of the final state's bits>.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "deck_engine.hpp"
#include "dem/engine.hpp"
#include "formats/lammps_data.hpp"
#include "stage/tool_help.hpp"

namespace {

// FNV-1a over the bits of the final state (all scaled derivatives, forces, springs): two
// builds of the engine that print the same digest computed the same trajectory.
std::uint64_t state_digest(const gsr::dem::EngineSnapshot& s) {
  std::uint64_t h = 1469598103934665603ull;
  auto eat = [&h](double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    for (int k = 0; k < 8; ++k) {
      h ^= (b >> (8 * k)) & 0xffu;
      h *= 1099511628211ull;
    }
  };
  for (const auto* q : {&s.x, &s.y, &s.theta})
    for (const std::vector<double>& a : *q)
      for (double v : a) eat(v);
  for (const auto* a : {&s.fx, &s.fy, &s.torque})
    for (double v : *a) eat(v);
  for (const gsr::dem::ContactRecord& c : s.pairs) {
    eat(c.xi);
    eat(double(c.touching + 2 * c.sliding));
  }
  return h;
}

}  // namespace

const char* const kUsage = R"(dem_window: one timed window of the engine, the counterpart of a LAMMPS window of
../shared/bench/lammps/run_bench.sh (same data file, same law, same steps).

usage: dem_window DATA_FILE fall0|fall1|dense NRUN [gear|vv_half|gear-trapezoid]
  DATA_FILE  a LAMMPS data file (rl_N*_s1.data for fall0/fall1, settled_N*.data for dense)
  fall0      time steps 0..NRUN after loading the rain-like start
  fall1      run NRUN steps untimed, then time steps NRUN..2 NRUN
  dense      time NRUN steps from the settled packing
  gear       the engine's Gear scheme (default); vv_half: velocity Verlet as LAMMPS;
             gear-trapezoid: Gear with the trapezoid tangential spring (not the deck's law)
Prints: gsr_ns_per_particle_step N=<mobile> phase=<phase> value=<ns>. Writes no file.
Example: dem_window ../shared/bench/lammps/data/rl_N3600_s1.data fall1 20000
)";

int main(int argc, char** argv) {
  if (gsr::stage::answered_help_or_version(argc, argv, kUsage)) return 0;
  using namespace gsr::dem;
  if (argc < 4) {
    std::fprintf(stderr, "usage: dem_window DATA_FILE fall0|fall1|dense NRUN [gear|vv_half|gear-trapezoid]\n");
    return 2;
  }
  const std::string path = argv[1], phase = argv[2];
  const std::size_t nrun = std::strtoul(argv[3], nullptr, 10);
  const std::string scheme = argc > 4 ? argv[4] : "gear";
  if ((phase != "fall0" && phase != "fall1" && phase != "dense") || nrun == 0 ||
      (scheme != "gear" && scheme != "vv_half" && scheme != "gear-trapezoid")) {
    std::fprintf(stderr, "dem_window: bad PHASE, NRUN or SCHEME\n");
    return 2;
  }
  try {
    const LammpsData d = read_lammps_data(path);
    const Packing p = d.packing();
    const bool trapezoid = scheme == "gear-trapezoid";
    EngineParams e = gsr::bench::deck_engine_params(p, trapezoid ? "gear" : scheme);
    if (trapezoid) e.contact.tangential_spring = TangentialSpring::trapezoid;
    Engine eng(p, e);
    if (phase == "fall1") eng.run(nrun);
    const auto t0 = std::chrono::steady_clock::now();
    eng.run(nrun);
    const auto t1 = std::chrono::steady_clock::now();
    const double ns = std::chrono::duration<double, std::nano>(t1 - t0).count();
    const std::size_t mobile = d.count_type(1);
    std::fprintf(stderr, "dem_window: %s phase=%s steps=%zu scheme=%s wall=%.3fs contacts=%zu "
                 "rebuilds=%zu pairs=%zu digest=%016llx\n", path.c_str(), phase.c_str(), nrun,
                 scheme.c_str(), ns * 1e-9, eng.touching_contacts(), eng.neighbor_rebuilds(),
                 eng.pairs().size(), (unsigned long long)state_digest(eng.snapshot()));
    std::printf("gsr_ns_per_particle_step N=%zu phase=%s value=%.2f\n", mobile, phase.c_str(),
                ns / (double(mobile) * double(nrun)));
  } catch (const gsr::Error& err) {
    std::fprintf(stderr, "dem_window: %s\n", err.what());
    return err.exit_code();
  }
}
