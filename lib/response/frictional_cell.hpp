#pragma once
// A periodic cell compressed with friction (periodic_cell.hpp compresses without): the
// grains keep their tangential springs, capped by Coulomb, through the whole compression,
// so the cell jams looser and less coordinated, as a frictional layer does. It answers
// whether a medium of a layer's coordination, measured without clamps, keeps C13 = C31.
//
//   PeriodicCell cell = compress_frictional_cell(radii, law, {.pressure = p}, seed);
//   CellStiffness c = periodic_cell_stiffness(cell, model);   // the springs come with the cell

#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/contact_law.hpp"
#include "response/periodic_cell.hpp"

namespace gsr::response {

struct FrictionalCompressionOptions {
  double pressure = 0;               // target (sxx + syy) / 2, compressive, force / length
  double pressure_tolerance = 1e-2;  // relative: each resize is a new loading history
  double unloading = 0.2;            // compressed to pressure (1 + unloading) first, then unloaded
  double initial_solid_fraction = 0.60;
  double jamming_step = 0.005;       // solid-fraction step while the cell carries (almost) nothing
  double force_tolerance = 1e-9;     // of the minimisation, per disc (force and torque / radius), in units of pressure x mean diameter
  std::size_t max_steps = 40'000'000;  // FIRE steps over the whole compression
};

// Discs with these radii placed uniformly at random in a square cell and compressed with
// the law's normal springs, its tangential springs and Coulomb cap (no dashpot), the linear
// normal law, k_t <= k_n and the rectangle spring rule only: at each cell size the discs and their rotations relax to rest (FIRE with
// the springs advanced by the contact points' relative motion, as the engine advances
// them), the cell shrinks in steps of jamming_step until it carries a pressure, and then
// moves by secant steps, shrinking or growing, until the pressure is within tolerance of
// pressure (1 + unloading); then it is unloaded the same way to the pressure, so that the
// contacts that slid during the compression stick and move inside their Coulomb cones
// (the layers' contacts are inside theirs; cell_balance tells how far).
// Last, the discs with fewer than 2 contacts (they carry nothing) are removed, repeatedly,
// and the rest relaxed again. (A disc on 2 contacts carries load here; it is kept.) Positions in [0, width) x [0, height); the touching pairs'
// springs in cell.springs.
PeriodicCell compress_frictional_cell(const std::vector<double>& radius, const dem::ContactCoefficients& law,
                                      const FrictionalCompressionOptions& options, std::uint64_t seed);

// The largest out-of-balance force or torque / radius on a disc of the cell under the law
// with its springs (no motion), and the largest |f_t| / (mu f_n) over its contacts: the
// checks of a frictional static state.
struct CellBalance {
  double max_force = 0, max_coulomb_ratio = 0;
};
CellBalance cell_balance(const PeriodicCell& cell, const dem::ContactCoefficients& law);

}  // namespace gsr::response
