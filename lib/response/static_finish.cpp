#include "response/static_finish.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace gsr::response {
namespace {

// How far inside its Coulomb cap a contact that the solve leaves at the cap is drawn.
constexpr double kInsideCap = 1e-6;

// The engine counts a spring at its Coulomb cap as sliding, at rest too, so a solved
// network with such contacts would wait for the dynamics to move them off it. Instead
// the springs at the cap (or within kInsideCap of it: a spring the solve left sliding sits
// on the cap to round-off) are drawn inside it by kInsideCap of the cap and the network
// solved again with every contact sticking: the out-of-balance force so made is shared by each
// grain's contacts, and each contact ends strictly inside its cap -- a sticking static
// equilibrium whose spring history differs from the solve's by kInsideCap. Returns the
// number of springs so drawn, or -1 if no sticking equilibrium was reached (else it is
// written into the snapshot).
long stick_inside_cap(dem::EngineSnapshot& snapshot, const dem::EngineParams& model, double tolerance) {
  const StaticNetwork net(snapshot, model);
  StaticState s = net.state();
  const StaticForces f = net.forces(s, snapshot.external_fx, snapshot.external_fy);
  long drawn = 0;
  for (std::size_t k = 0; k < net.contacts().size(); ++k) {
    const StaticNetwork::Contact& c = net.contacts()[k];
    const double k_t = dem::tangential_stiffness(model.contact, f.overlap[k], snapshot.radius[c.i], snapshot.radius[c.j]);
    const double cap = model.contact.mu * std::max(f.f_n[k], 0.0);
    const double ft = -k_t * s.xi[k];
    if (cap > 0.0 && std::fabs(ft) >= (1.0 - kInsideCap) * cap) {
      s.xi[k] = (ft < 0.0 ? 1.0 : -1.0) * (1.0 - kInsideCap) * cap / k_t;
      ++drawn;
    }
  }
  const std::vector<std::int8_t> sticking(net.contacts().size(), 0);
  const PolishResult p = net.polish(s, snapshot.external_fx, snapshot.external_fy, tolerance, 20, false, &sticking);
  if (!p.converged || !p.network_intact()) return -1;
  for (const std::int8_t r : net.regimes(s))  // the natural regimes, whatever s.slip holds
    if (r != 0) return -1;
  net.write_back(s, snapshot.external_fx, snapshot.external_fy, snapshot);
  return drawn;
}

}  // namespace

StaticFinish finish_statically(dem::Engine& engine, double tolerance_over_weight) {
  StaticFinish out;
  dem::EngineSnapshot snapshot = engine.snapshot();
  const double mean_weight = mean_grain_weight(snapshot, engine.params());
  if (mean_weight == 0.0) {
    out.why_not = "no mobile grain";
    return out;
  }
  const double tolerance = tolerance_over_weight * mean_weight;
  try {
    out.polish = polish_snapshot(snapshot, engine.params(), tolerance);
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::internal) throw;  // a model the static network refuses
    out.why_not = e.what();  // a singular or diverging network: the dynamics goes on
    return out;
  }
  if (!out.polish.converged) out.why_not = "Newton did not converge";
  else if (out.polish.opened) out.why_not = std::to_string(out.polish.opened) + " contacts opened";
  else if (out.polish.new_overlaps) out.why_not = std::to_string(out.polish.new_overlaps) + " contacts closed";
  if (!out.why_not.empty()) return out;
  const long drawn = stick_inside_cap(snapshot, engine.params(), tolerance);
  if (drawn < 0) {
    out.why_not = "the contacts at the Coulomb cap found no sticking equilibrium";
    return out;
  }
  out.drawn_inside_cap = static_cast<std::size_t>(drawn);
  // The solve is a small correction: a grain moved by half the neighbour-list skin or more
  // may meet pairs the network does not hold (and a diverged Newton step on a nearly free
  // grain moves it far, past a round-off floor that then grows with its coordinate).
  const double reach = 0.5 * engine.params().skin;
  for (std::size_t i = 0; i < snapshot.radius.size(); ++i) {
    const double dx = snapshot.x[0][i] - engine.x(i), dy = snapshot.y[0][i] - engine.y(i);
    if (!(dx * dx + dy * dy < reach * reach)) {
      out.why_not = "grain " + std::to_string(i) + " moved by half the neighbour-list skin or more";
      return out;
    }
  }
  engine = dem::Engine(snapshot, engine.params());
  out.applied = true;
  return out;
}

}  // namespace gsr::response
