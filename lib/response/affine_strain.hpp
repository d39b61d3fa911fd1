#pragma once
// The pieces every static stiffness measurement shares (the clamped layer of
// network_stiffness.hpp and the periodic cell of periodic_cell.hpp): a homogeneous strain
// applied to a snapshot, the relaxation of its network with each contact's force and branch
// vector handed to the caller (the two factors of a Love-Weber stress), and the five
// constants by central differences of the stress.

#include <cstddef>
#include <functional>
#include <vector>

#include "dem/engine.hpp"
#include "response/static_network.hpp"

namespace gsr::response {

struct Strain {
  double xx = 0, zz = 0, shear = 0;  // shear: engineering, u_x = shear (y - y_mid)
};

struct Stress {
  double xx = 0, zz = 0, xz = 0;  // tension positive, xz symmetrised
};

// ref deformed homogeneously by e about (x_mid, y_mid): the positions, the period, the
// pairs' x shifts (an image ref_shift_y[k] up moves by shear ref_shift_y[k] along x) and the
// tangential springs of the touching pairs (the affine change of their tangential
// separation). ref_shift_y holds one y shift per pair in a cell periodic in y, and is
// empty for a layer (no y period); shift_y receives the strained y shifts (as many).
dem::EngineSnapshot affinely_strained(const dem::EngineSnapshot& ref, const std::vector<double>& ref_shift_y,
                                      double x_mid, double y_mid, const Strain& e, std::vector<double>& shift_y);

// What the polishes of one measurement did, worst over them.
struct PolishRecord {
  int max_iterations = 0;
  bool converged = true;
  std::size_t max_at_coulomb = 0, max_opened = 0;
  void add(const PolishResult& p);
};

// One contact of a relaxed network: the force on its disc j and the branch vector from i
// to j (images included).
struct ContactArm {
  double fx, fy, lx, ly;
};

// The network relaxed to static equilibrium under the external forces (fx, fy), from its own
// state; visit(pair index in the snapshot, arm) for every network contact. Returns the
// relaxed state.
StaticState relax_network(const StaticNetwork& net, const std::vector<double>& fx, const std::vector<double>& fy,
                          double tolerance, PolishRecord& record,
                          const std::function<void(std::size_t, const ContactArm&)>& visit);

// The stiffness by central differences: stress(+e) - stress(-e) over 2 e for each of the
// strains xx, zz, shear of size e, evaluated in that order, plus before minus.
struct CentralConstants {
  double c11 = 0, c31 = 0, c13 = 0, c33 = 0, c55 = 0;
};
CentralConstants central_constants(const std::function<Stress(const Strain&)>& stress, double e);

// The constants and the worst polish into a measurement's result (NetworkStiffness,
// CellStiffness: the same field names).
template <class Result>
void store_measurement(Result& out, const CentralConstants& c, const PolishRecord& record) {
  out.c11 = c.c11;
  out.c31 = c.c31;
  out.c13 = c.c13;
  out.c33 = c.c33;
  out.c55 = c.c55;
  out.max_iterations = record.max_iterations;
  out.converged = record.converged;
  out.max_at_coulomb = record.max_at_coulomb;
  out.max_opened = record.max_opened;
}

}  // namespace gsr::response
