// Static equilibrium on a fixed contact network: the forces of the engine's contact law at
// rest (no dashpot; Coulomb cap as in the engine), their Jacobian, and Newton iterations that
// remove the out-of-balance forces a dynamic relaxation leaves behind.
//
// Why: the equilibrium tests let the bottom carry the weight to 1e-4 of the weight, that
// is about 0.2 F0 at the paper's size -- far more than the 1e-6 F0 the response needs.
// In the linear regime (no contact made or broken, none sliding) the static state is
// unique, so a few Newton steps from the relaxed dynamic state reach it exactly; the
// derivation of the Jacobian is in docs/response.md.
//
//   StaticNetwork net(snapshot, params);     // the touching contacts of the snapshot
//   StaticState s = net.state();             // positions and springs
//   PolishResult r = net.polish(s, ext_fx, ext_fy);
//   net.write_back(s, snapshot);             // a snapshot at rest in that state
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "dem/engine.hpp"
#include "response/sparse_lu.hpp"

namespace gsr::response {

// Positions of all discs and the tangential spring of every network contact.
struct StaticState {
  std::vector<double> x, y, theta;
  std::vector<double> xi;  // per network contact, signed length along t (contact_law.hpp)
  // Empty: each contact sticks or slides by the Coulomb cap. Inside polish(): the frozen
  // regime of each contact (0 sticking, +1 / -1 sliding with that sign of f_t).
  std::vector<std::int8_t> slip;
};

// Forces at a static state: per disc the sum of contact forces, weight and external
// force (zero at equilibrium; on fixed discs the force the grains exert on them), and
// per contact its normal force, tangential force and overlap.
struct StaticForces {
  std::vector<double> fx, fy, torque;
  std::vector<double> f_n, f_t, overlap;
};

struct PolishResult {
  int iterations = 0;
  double max_residual = 0.0;      // largest force or torque/radius left on a mobile disc
  double tolerance = 0.0;         // the one used: the requested one or the round-off floor
  bool converged = false;
  std::size_t opened = 0;         // network contacts with overlap <= 0 at the end
  std::size_t at_coulomb = 0;     // network contacts at the Coulomb cap (sliding) at the end
  std::size_t new_overlaps = 0;   // non-network candidate pairs that overlap at the end
  bool network_intact() const { return opened == 0 && new_overlaps == 0; }
};

class StaticNetwork {
 public:
  struct Contact {
    std::uint32_t i, j;
    double shift;            // separation (x_j - x_i + shift, y_j - y_i + shift_y)
    double shift_y;          // 0 but in a cell periodic in y (response/periodic_cell.hpp)
    std::size_t pair_index;  // index into the snapshot's pairs
  };

  // The network is the set of touching pairs of the snapshot; the springs are taken
  // from it. Every normal law and lever arm of the engine's law (at rest the Coulomb cap
  // on the total and on the elastic normal force are the same).
  StaticNetwork(const dem::EngineSnapshot& snapshot, const dem::EngineParams& params);
  // The same in a cell periodic in y as well: pair k's y separation is y_j - y_i + shift_y[k]
  // (one entry per snapshot pair). With nothing fixed the cell's rigid translations are
  // the only free motions, which the Jacobian's small diagonal stiffness takes up.
  StaticNetwork(const dem::EngineSnapshot& snapshot, const dem::EngineParams& params,
                const std::vector<double>& shift_y);

  const std::vector<Contact>& contacts() const { return contacts_; }
  std::size_t mobile_dofs() const { return 3 * mobile_.size(); }
  StaticState state() const;

  // Forces at state s with external forces (ext_fx, ext_fy) per disc.
  StaticForces forces(const StaticState& s, const std::vector<double>& ext_fx,
                      const std::vector<double>& ext_fy) const;

  // Newton iterations until every mobile disc's residual force (and torque / radius) is
  // below tolerance (absolute, force units) or the round-off floor 16 k ulp(largest
  // coordinate) if that is larger; at most max_iterations, and none after three in a row
  // that fail to halve the residual. Springs follow the
  // displacement incrementally, as in the engine: xi += dr . t - a_i dtheta_i - a_j dtheta_j.
  // reuse: modified Newton on the factorization of factorize() (if one was made).
  // frozen: keep these regimes (stick / slide per contact) instead of letting sticking
  // contacts that pass the cap start to slide (the static method's sticking network).
  PolishResult polish(StaticState& s, const std::vector<double>& ext_fx, const std::vector<double>& ext_fy,
                      double tolerance, int max_iterations = 20, bool reuse = false,
                      const std::vector<std::int8_t>* frozen = nullptr) const;
  // The regime of every contact at s by the Coulomb cap: 0 sticking, +-1 sliding.
  std::vector<std::int8_t> regimes(const StaticState& s) const;

  // Factorizes the stiffness at s once; linear_response and polish(reuse) then only
  // back-substitute (thread-safe: solves on the shared factorization are serialised).
  void factorize(const StaticState& s);

  // The linear response: displacement of every mobile disc (dx, dy, dtheta per disc,
  // zero for fixed ones) solving K u = f for extra forces f, K the stiffness at s (or at
  // the state given to factorize(), if it was called).
  void linear_response(const StaticState& s, const std::vector<double>& fx, const std::vector<double>& fy,
                       std::vector<double>& ux, std::vector<double>& uy, std::vector<double>& utheta) const;
  // Moves s by the displacement u, the springs following incrementally.
  void displace(StaticState& s, const std::vector<double>& ux, const std::vector<double>& uy,
                const std::vector<double>& utheta) const;

  // Puts state s into the snapshot: positions, springs, everything at rest (all higher
  // derivatives zero), forces of the last evaluation = contact + external forces.
  void write_back(const StaticState& s, const std::vector<double>& ext_fx, const std::vector<double>& ext_fy,
                  dem::EngineSnapshot& snapshot) const;

 private:
  struct Factorization {
    std::unique_ptr<SparseLu> lu;
    mutable std::mutex lock;
  };
  std::shared_ptr<const Factorization> factor(const StaticState& s) const;  // J at s
  void solve(const Factorization& f, std::vector<double>& rhs) const;       // rhs := J^-1 rhs

  std::shared_ptr<const Factorization> reference_lu_;

  dem::EngineParams params_;
  dem::EngineSnapshot base_;             // radii, fixed flags, candidate pairs
  std::vector<Contact> contacts_;
  std::vector<double> pair_shift_y_;     // per snapshot pair; empty: not periodic in y
  std::vector<std::int64_t> dof_of_;     // disc -> first mobile DOF, -1 for fixed
  std::vector<std::uint32_t> mobile_;    // mobile discs
  std::vector<double> mass_;
};

// The mean weight of the snapshot's mobile grains (0 if it has none): the unit of the
// polish tolerances.
double mean_grain_weight(const dem::EngineSnapshot& s, const dem::EngineParams& model);

// Polishes the snapshot's touching network to static equilibrium (tolerance in force units)
// and writes the state back into it. A pair a hair apart may close (or a contact a hair
// deep open) when the polish removes the last out-of-balance forces: it then joins
// (leaves) the network with a zero spring, and the polish runs again from where it got to
// -- also when the change kept it from converging -- at most extra_rounds more times.
// Stops early when a polish fails on an intact network. Returns the last polish.
PolishResult polish_snapshot(dem::EngineSnapshot& snapshot, const dem::EngineParams& model, double tolerance,
                             int extra_rounds = 3);

}  // namespace gsr::response
