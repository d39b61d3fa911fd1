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

void refresh_damping(EngineSnapshot& s, const EngineParams& params) {
  ParticleState discs;
  discs.resize(s.radius.size());
  for (std::size_t i = 0; i < s.radius.size(); ++i) discs.set_disc(i, s.radius[i], params.density, s.fixed[i] != 0);
  for (ContactRecord& c : s.pairs) {
    const double m_eff = effective_mass(discs.mass[c.i], discs.fixed[c.i] != 0, discs.mass[c.j], discs.fixed[c.j] != 0);
    c.damping = damping_coefficient(params.contact, m_eff);
  }
}

}  // namespace gsr::dem
