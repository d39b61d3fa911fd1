// Reader for the LAMMPS data files of the reference scene (bench/lammps/data/*.data):
// header counts and box, "Atoms # sphere" (id type diameter density x y z [ix iy iz]),
// optional "Velocities" (id vx vy vz wx wy wz). Type 1 = mobile, type 2 = fixed bottom.
// The per-atom density column is kept but not used for masses: the deck sets
// density/disc 1, i.e. m = pi R^2 (EngineParams::density).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/state.hpp"

namespace gsr::dem {

struct LammpsData {
  std::string path;
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0;
  // Sorted by atom id.
  std::vector<long> id;
  std::vector<int> type;
  std::vector<double> diameter, density, x, y, vx, vy, wz;
  std::size_t count_type(int t) const;
  // Discs in id order, x unwrapped with the image flags if present; type 2 fixed.
  Packing packing() const;
};

// Throws gsr::Error::input naming the file and the line.
LammpsData read_lammps_data(const std::string& path);

// The parameters the reference deck (in.rl) derives from a packing: P = total weight of
// the mobile discs / W, k_n = kappa P, k_t = kt_ratio k_n, gamma_n = 2 sqrt(k_n/m_eff_min)
// with m_eff_min = pi R_min^2 / 2, t_c = pi sqrt(m_eff_min / k_n), dt = t_c / steps_per_tc.
struct DeckParams {
  double pressure = 0, k_n = 0, k_t = 0, gamma_n = 0, m_eff_min = 0, t_c = 0, dt = 0;
  ContactCoefficients contact;  // ContactCoefficients::lammps_hooke_history
};
DeckParams lammps_deck_params(const Packing& p, double gravity = 1.0, double kappa = 1000.0,
                              double kt_ratio = 0.5, double mu = 0.5, double r_min = 0.5,
                              double steps_per_tc = 50.0);

}  // namespace gsr::dem
