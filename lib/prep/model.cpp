#include "prep/model.hpp"

#include <cmath>

#include "core/error.hpp"

namespace gsr::prep {

double mean_square_radius(const GrainsParams& g) {
  const double a = g.r_min, b = g.r_min * g.r_max_over_r_min;
  return (a * a + a * b + b * b) / 3.0;
}

double target_width(const GrainsParams& g, const BoxParams& box) {
  return std::sqrt(box.layer_aspect_ratio * static_cast<double>(g.count) * dem::pi * mean_square_radius(g) /
                   box.expected_solid_fraction);
}

namespace {

// The position of the part called `name` in `list` ("" is the first, the key absent).
template <class List>
std::uint8_t part_of(List list, const std::string& name, const std::string& file, const std::string& key,
                     const std::string& what) {
  if (name.empty()) return 0;
  if (const auto k = dem::part_index(list, name)) return *k;
  throw Error::input("unknown " + what,
                     {.file = file, .key = key, .value = name, .expected = "one of " + dem::part_names(list)});
}

}  // namespace

std::uint8_t normal_law_of(const ContactParams& contact, const std::string& file) {
  return part_of(dem::NormalLaws{}, contact.normal_law, file, "contact.normal_law", "normal law");
}

std::uint8_t tangential_law_of(const ContactParams& contact, const std::string& file) {
  return part_of(dem::TangentialLaws{}, contact.tangential_law, file, "contact.tangential_law", "tangential law");
}

dem::EngineParams engine_params(const GrainsParams& grains, const ContactParams& contact,
                                const IntegratorParams& integrator, const dem::Packing& packing) {
  double mobile_mass = 0.0;
  for (std::size_t i = 0; i < packing.size(); ++i)
    if (!packing.fixed[i]) mobile_mass += grains.density * dem::pi * packing.radius[i] * packing.radius[i];
  if (!(mobile_mass > 0.0) || !(packing.width > 0.0))
    throw Error::input("a packing needs mobile grains and a positive width to set the stiffness");
  const double pressure = mobile_mass * grains.gravity / packing.width;

  dem::EngineParams e;
  e.density = grains.density;
  e.gravity = grains.gravity;
  e.contact.k_n = contact.kappa * pressure;
  e.contact.k_t = contact.kt_over_kn * e.contact.k_n;
  e.contact.mu = contact.mu;
  e.contact.zeta = contact.damping_ratio;
  const double m_min = grains.density * dem::pi * grains.r_min * grains.r_min / 2.0;
  if (contact.damping == "lammps-single") {
    e.contact.damping = dem::DampingModel::lammps_single;
    e.contact.gamma_n = 2.0 * contact.damping_ratio * std::sqrt(e.contact.k_n / m_min);
  } else {
    e.contact.damping = dem::DampingModel::pair_ratio;
  }
  e.contact.clip_normal = true;
  e.contact.coulomb = dem::CoulombNormal::total;
  e.contact.lever = dem::LeverArm::overlap_midpoint;
  e.contact.tangential_spring = contact.tangential_spring == "trapezoid" ? dem::TangentialSpring::trapezoid
                                                                       : dem::TangentialSpring::rectangle;
  e.contact.normal_law = normal_law_of(contact);
  e.contact.tangential_law = tangential_law_of(contact);
  const double t_c = dem::pi * std::sqrt(m_min / e.contact.k_n);
  e.dt = t_c / static_cast<double>(integrator.steps_per_contact_time);
  e.scheme = integrator.scheme == "velocity-verlet" ? dem::Scheme::velocity_verlet : dem::Scheme::gear4;
  e.skin = integrator.verlet_skin_over_r_min * grains.r_min;
  return e;
}

}  // namespace gsr::prep
