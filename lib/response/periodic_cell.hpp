// A gravity-free cell periodic in x and in y: the control experiment for the stiffness
// measured through clamps (network_stiffness.hpp). A layer's C13 and C31 come from two
// strains imposed through different boundaries (the periodic width, the clamped layers);
// in a periodic cell both strains are homogeneous deformations of the cell, so C13 and C31
// differ only by the prestress terms of the Cauchy stress (of order pressure / stiffness).
// The same cell cut into a slab and measured through clamps then shows what the clamps do.
//
//   PeriodicCell cell = compress_cell(radii, law, {.pressure = p}, seed);   // jammed, isotropic
//   CellStiffness c = periodic_cell_stiffness(cell, model);                // no clamps
//   dem::EngineSnapshot slab = clamped_slab_of(cell);                      // for network_stiffness
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dem/engine.hpp"
#include "response/network_stiffness.hpp"

namespace gsr::response {

// The tangential spring of a touching pair i < j (contact_law.hpp's xi and sliding flag).
struct CellSpring {
  std::uint32_t i, j;
  double xi;
  std::uint8_t sliding;
};

struct PeriodicCell {
  double width = 0, height = 0;  // the periods along x and y
  std::vector<double> x, y, radius;
  std::vector<CellSpring> springs;   // in (i, j) order; empty: every spring at zero
  std::size_t rattlers_removed = 0;  // by the compression: discs with too few contacts
};

struct CompressionOptions {
  double pressure = 0;                // target (sxx + syy) / 2, compressive, force / length
  double pressure_tolerance = 2e-3;   // relative
  double initial_solid_fraction = 0.80;
  double force_tolerance = 1e-9;      // of the minimisation, per disc, in units of pressure x mean diameter
  std::size_t max_steps = 20'000'000; // FIRE steps over the whole compression
};

// Discs with these radii placed uniformly at random in a square cell (overlaps allowed)
// and compressed without friction to the target pressure: at each cell size the elastic
// energy of the law's normal springs (the linear law only) is minimised (FIRE, Bitzek et
// al. 2006), and the size is bracketed and then found by regula falsi in solid fraction
// until the pressure is within tolerance. Then the discs with fewer than 3 contacts (which
// a frictionless packing does not load) are removed, repeatedly, and the rest relaxed
// again. The positions lie in [0, width) x [0, height).
PeriodicCell compress_cell(const std::vector<double>& radius, const dem::ContactCoefficients& law,
                           const CompressionOptions& options, std::uint64_t seed);

// Mean pressure (sxx + syy) / 2 of the law's elastic normal forces in the cell, compressive.
double cell_pressure(const PeriodicCell& cell, const dem::ContactCoefficients& law);

struct CellStiffness {
  double c11 = 0, c13 = 0, c31 = 0, c33 = 0, c55 = 0;  // force / length (2D), as network_stiffness
  double pressure = 0;                                   // of the reference, with the model's law
  double z = 0;                                          // contacts per disc, rattlers included
  std::size_t contacts = 0, rattlers = 0;                // rattlers: discs with no contact
  int max_iterations = 0;
  bool converged = true;
  std::size_t max_at_coulomb = 0, max_opened = 0;
};

// The plane-strain stiffness of the cell's contact network under the model's contact law
// (gravity ignored), each tangential spring starting from the cell's: each homogeneous strain
// (xx, yy, shear with the images of the y period displaced along x) is applied to the cell
// and every disc with both signs, the network relaxes to static equilibrium, and the
// central difference of the Love-Weber stress of the whole cell gives the constants. One
// disc is held in place to fix the cell's rigid translations; its torque is the one
// equation left out (an error of order 1 / N).
CellStiffness periodic_cell_stiffness(const PeriodicCell& cell, const dem::EngineParams& model, double strain = 1e-8,
                                      double polish_tolerance = 0.0);

// The cell as a layer periodic in x only: cut at y = 0, the discs within the largest
// diameter of the cut fixed (they carry every contact across it, so each mobile disc keeps
// all its contacts and its equilibrium), no gravity, the cell's springs. network_stiffness()
// and network_stiffness_profile() then measure it through their clamps as they measure a
// deposited layer.
dem::EngineSnapshot clamped_slab_of(const PeriodicCell& cell);

// One packing's C13 / C31 question, each measurement with the default clamps and margins:
// the layer through its clamps (the imposed strains; and one band's own stress against its
// own strain), and a periodic cell of the layer's mobile grains compressed to P / 2 (the
// vertical stress at mid-depth, P the layer's weight per unit width; its rattlers removed)
// under the same law, without friction (compress_cell) or with the law's friction
// (compress_frictional_cell), measured periodic and as a slab through clamps in the same
// two ways.
struct ClampTest {
  double unit = 0;  // P
  NetworkStiffness layer, cell_slab;   // imposed strains through the clamps
  BandStiffness layer_band, cell_slab_band;  // one band, its own strain
  CellStiffness cell;                  // periodic, no clamps
  double cell_solid_fraction = 0;  // of the cell without its rattlers
  std::size_t cell_discs = 0, cell_rattlers_removed = 0;
  bool frictional_cell = false;  // the cell compressed with friction
  int cell_redraws = 0;          // frictional cells drawn again: a singular static network
};
ClampTest clamp_test(const dem::EngineSnapshot& packing, const dem::EngineParams& model, std::uint64_t seed,
                     bool frictional_cell = false);

// clamp_test() of every input, `threads` packings at a time; the results in the inputs'
// order, the same bits for any thread count (each packing's work is its own). A bad-input
// error (a layer too thin for the clamps) names the input's file.
struct ClampTestInput {
  std::string file;
  dem::EngineSnapshot packing;
  dem::EngineParams model;
  std::uint64_t seed = 0;
  bool frictional_cell = false;
};
std::vector<ClampTest> clamp_tests(const std::vector<ClampTestInput>& inputs, unsigned threads);

}  // namespace gsr::response
