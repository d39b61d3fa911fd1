// The microstructure of a packing artifact (equilibrate's gsr.packing, `microstructure/`)
// as the tables and the overload read it; the schema (formats/schemas.cpp) has checked
// every extent and range before this reads.
#pragma once

#include <cstdint>
#include <vector>

#include "artifact/reader.hpp"

namespace gsr::equilibrium {

struct PackingMicrostructure {
  double phi_bulk = 0.0, z_all = 0.0;
  double h = 0.0, d_mean = 0.0;  // layer thickness and mean diameter
  double a2 = 0.0, a4 = 0.0;     // contact-angle anisotropies (of the fabric)
  std::vector<double> angle_bin_centers, contact_angle_density, force_angle_density;
};

inline PackingMicrostructure read_microstructure(const artifact::ArtifactReader& in) {
  PackingMicrostructure m;
  m.phi_bulk = in.doubles("microstructure/phi_bulk")[0];
  m.z_all = in.doubles("microstructure/z_all")[0];
  m.h = in.doubles("microstructure/h")[0];
  m.d_mean = in.doubles("microstructure/d_mean")[0];
  // fabric: <nx nx>, <nx ny>, <ny ny>, anisotropy, a2, theta2, a4, theta4
  const auto fabric = in.doubles("microstructure/fabric");
  m.a2 = fabric[4];
  m.a4 = fabric[6];
  m.angle_bin_centers = in.doubles("microstructure/angle_bin_centers");
  m.contact_angle_density = in.doubles("microstructure/contact_angle_density");
  m.force_angle_density = in.doubles("microstructure/force_angle_density");
  return m;
}

}  // namespace gsr::equilibrium
