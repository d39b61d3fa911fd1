#include "response/affine_strain.hpp"

#include <algorithm>
#include <cmath>

#include "dem/contact_law.hpp"

namespace gsr::response {

dem::EngineSnapshot affinely_strained(const dem::EngineSnapshot& ref, const std::vector<double>& ref_shift_y,
                                      double x_mid, double y_mid, const Strain& e, std::vector<double>& shift_y) {
  dem::EngineSnapshot s = ref;
  for (std::size_t i = 0; i < s.radius.size(); ++i) {
    const double x0 = ref.x[0][i] - x_mid, y0 = ref.y[0][i] - y_mid;
    s.x[0][i] = ref.x[0][i] + e.xx * x0 + e.shear * y0;
    s.y[0][i] = ref.y[0][i] + e.zz * y0;
  }
  s.width = ref.width * (1.0 + e.xx);
  shift_y.resize(ref_shift_y.size());
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    dem::ContactRecord& p = s.pairs[k];
    const double sy = ref_shift_y.empty() ? 0.0 : ref_shift_y[k];
    const double dx = ref.x[0][p.j] - ref.x[0][p.i] + p.shift, dy = ref.y[0][p.j] - ref.y[0][p.i] + sy;
    if (p.touching) {
      const dem::PairGeometry<double> g = dem::pair_geometry(dx, dy, ref.radius[p.i], ref.radius[p.j]);
      p.xi += (e.xx * dx + e.shear * dy) * -g.ny + e.zz * dy * g.nx;  // t = (-n_y, n_x); the spring follows u_j - u_i
    }
    p.shift = (1.0 + e.xx) * p.shift + e.shear * sy;
    if (!ref_shift_y.empty()) shift_y[k] = (1.0 + e.zz) * sy;
  }
  return s;
}

void PolishRecord::add(const PolishResult& p) {
  max_iterations = std::max(max_iterations, p.iterations);
  converged = converged && p.converged;
  max_at_coulomb = std::max(max_at_coulomb, p.at_coulomb);
  max_opened = std::max(max_opened, p.opened);
}

StaticState relax_network(const StaticNetwork& net, const std::vector<double>& fx, const std::vector<double>& fy,
                          double tolerance, PolishRecord& record,
                          const std::function<void(std::size_t, const ContactArm&)>& visit) {
  StaticState st = net.state();
  record.add(net.polish(st, fx, fy, tolerance, 30));
  const StaticForces f = net.forces(st, fx, fy);
  for (std::size_t k = 0; k < net.contacts().size(); ++k) {
    const StaticNetwork::Contact& c = net.contacts()[k];
    const double lx = st.x[c.j] - st.x[c.i] + c.shift, ly = st.y[c.j] - st.y[c.i] + c.shift_y;
    const double len = std::sqrt(lx * lx + ly * ly), nx = lx / len, ny = ly / len;
    visit(c.pair_index, {f.f_n[k] * nx - f.f_t[k] * ny, f.f_n[k] * ny + f.f_t[k] * nx, lx, ly});
  }
  return st;
}

CentralConstants central_constants(const std::function<Stress(const Strain&)>& stress, double e) {
  const auto derivative = [&](const Strain& plus) {
    const Stress a = stress(plus), b = stress({-plus.xx, -plus.zz, -plus.shear});
    return Stress{(a.xx - b.xx) / (2 * e), (a.zz - b.zz) / (2 * e), (a.xz - b.xz) / (2 * e)};
  };
  const Stress by_xx = derivative({e, 0, 0}), by_zz = derivative({0, e, 0}), by_shear = derivative({0, 0, e});
  return {by_xx.xx, by_xx.zz, by_zz.xx, by_zz.zz, by_shear.xz};
}

}  // namespace gsr::response
