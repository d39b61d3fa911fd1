// Rough timing of the engine: ns per mobile particle-step on a LAMMPS data file with the
// deck's law (bench/lammps/in.rl). Usage: dem_bench [FILE] [STEPS] [SKIP]
// SKIP steps are run first (untimed), e.g. 20000 to time the deposition phase fall1.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "dem/engine.hpp"
#include "dem/lammps_data.hpp"

int main(int argc, char** argv) {
  using namespace gsr::dem;
  try {
    const std::string path = argc > 1 ? argv[1]
                                      : std::string(GSR_SOURCE_DIR) +
                                            "/../shared/bench/lammps/data/rl_N900_s1.data";
    const std::size_t steps = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 2000;
    const std::size_t skip = argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 0;
    const LammpsData d = read_lammps_data(path);
    const Packing p = d.packing();
    const DeckParams deck = lammps_deck_params(p);
    EngineParams e;
    e.contact = deck.contact;
    e.dt = deck.dt;
    e.skin = 0.2;
    Engine eng(p, e);
    eng.run(skip);
    const auto t0 = std::chrono::steady_clock::now();
    eng.run(steps);
    const auto t1 = std::chrono::steady_clock::now();
    const double ns = std::chrono::duration<double, std::nano>(t1 - t0).count();
    const double mobile = double(d.count_type(1));
    std::printf("dem_ns_per_particle_step file=%s steps=%zu skip=%zu ns=%.2f contacts=%zu "
                "rebuilds=%zu pairs=%zu\n",
                path.c_str(), steps, skip, ns / (double(steps) * mobile),
                eng.touching_contacts(), eng.neighbor_rebuilds(), eng.pairs().size());
  } catch (const gsr::Error& err) {
    std::fprintf(stderr, "dem_bench: %s\n", err.what());
    return err.exit_code();
  }
}
