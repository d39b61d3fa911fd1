// From the workflow's physical parameters to the engine's, for one packing.
//
//   P     = total weight of the mobile grains / periodic width   (the paper's 2D pressure)
//   k_n   = kappa P,  k_t = (k_t/k_n) k_n
//   t_c   = pi sqrt(m_min / k_n), m_min = reduced mass of two discs of the smallest
//           radius of the law (density pi r_min^2 / 2): the undamped half period of the
//           smallest pair; dt = t_c / steps_per_contact_time
//   damping "critical-per-pair": every pair has damping ratio damping_ratio for its own
//           reduced mass (a contact with a fixed grain: the mobile grain's mass);
//           "lammps-single": one rate gamma_n = 2 zeta sqrt(k_n / m_min) for all pairs,
//           the LAMMPS reference deck's law (cross-checks only).
// The normal force is clipped at zero (no attraction) and the Coulomb cap uses the total
// normal force, as docs/dem-engine.md explains; the lever arm is R - delta/2. The elastic
// normal law (contact.normal_law) is the linear spring k_n delta unless the workflow names
// another law of dem::NormalLaws; the tangential spring's stiffness (contact.tangential_law)
// is the constant k_t unless it names another law of dem::TangentialLaws.
#pragma once

#include <cstdint>
#include <string>

#include "core/workflow.hpp"
#include "dem/engine.hpp"

namespace gsr::prep {

// Mean of R^2 for R uniform in [r_min, r_max]: (r_min^2 + r_min r_max + r_max^2) / 3.
double mean_square_radius(const GrainsParams& grains);

// Periodic width giving the layer its aspect ratio at the expected solid fraction:
// W = sqrt(aspect N pi <R^2> / phi)  (from N pi <R^2> = phi W h and W = aspect h).
double target_width(const GrainsParams& grains, const BoxParams& box);

// The position in dem::NormalLaws of contact.normal_law ("" is the linear spring). Throws
// Error::input naming the key, the file and the known laws for an unknown name.
std::uint8_t normal_law_of(const ContactParams& contact, const std::string& file = "");
// The same for contact.tangential_law in dem::TangentialLaws ("" is the constant k_t).
std::uint8_t tangential_law_of(const ContactParams& contact, const std::string& file = "");

// The engine parameters for `packing` (its mobile grains set P).
dem::EngineParams engine_params(const GrainsParams& grains, const ContactParams& contact,
                                const IntegratorParams& integrator, const dem::Packing& packing);

}  // namespace gsr::prep
