#include "dem/retime.hpp"

#include "core/error.hpp"

namespace gsr::dem {

EngineSnapshot retimed(EngineSnapshot s, double dt, Scheme scheme) {
  if (!(dt > 0.0) || !(s.dt > 0.0))
    throw Error::input("cannot retime a snapshot", {"", "dt", std::to_string(dt), "> 0"});
  const double f = dt / s.dt;
  for (Derivatives* d : {&s.x, &s.y, &s.theta}) {
    double scale = 1.0;
    for (int k = 1; k < 4; ++k) {
      scale *= f;
      const double factor = (k == 3 && scheme != Scheme::gear4) ? 0.0 : scale;
      for (double& q : (*d)[k]) q *= factor;
    }
  }
  s.dt = dt;
  s.scheme = scheme;
  return s;
}

ParticleState disc_properties(const EngineSnapshot& s, double density) {
  ParticleState discs;
  discs.resize(s.radius.size());
  for (std::size_t i = 0; i < s.radius.size(); ++i) discs.set_disc(i, s.radius[i], density, s.fixed[i] != 0);
  return discs;
}

}  // namespace gsr::dem
