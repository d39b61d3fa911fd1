#include "dem/state.hpp"

#include <cmath>

namespace gsr::dem {

void ParticleState::resize(std::size_t n) {
  radius.assign(n, 0.0);
  mass.assign(n, 0.0);
  inertia.assign(n, 0.0);
  inv_mass.assign(n, 0.0);
  inv_inertia.assign(n, 0.0);
  fixed.assign(n, 0);
  mobile.assign(n, 1.0);
  for (auto* d : {&x, &y, &theta})
    for (auto& v : *d) v.assign(n, 0.0);
}

void ParticleState::set_disc(std::size_t i, double r, double density, bool is_fixed) {
  radius[i] = r;
  mass[i] = density * pi * r * r;
  inertia[i] = 0.5 * mass[i] * r * r;
  fixed[i] = is_fixed ? 1 : 0;
  mobile[i] = is_fixed ? 0.0 : 1.0;
  // Fixed grains get zero inverse mass: nothing can accelerate them.
  inv_mass[i] = is_fixed ? 0.0 : 1.0 / mass[i];
  inv_inertia[i] = is_fixed ? 0.0 : 1.0 / inertia[i];
}

double Box::wrap(double xv) const {
  // Usually a single shift; floor handles a grain that travelled several periods.
  if (xv >= 0.0 && xv < width) return xv;
  xv -= width * std::floor(xv / width);
  if (xv < 0.0) xv += width;  // guard against rounding of the product
  return xv;
}

std::size_t Packing::add(double r, double px, double py, bool is_fixed, double pvx, double pvy,
                         double pomega, double ptheta) {
  radius.push_back(r);
  x.push_back(px);
  y.push_back(py);
  theta.push_back(ptheta);
  vx.push_back(pvx);
  vy.push_back(pvy);
  omega.push_back(pomega);
  fixed.push_back(is_fixed ? 1 : 0);
  return radius.size() - 1;
}

}  // namespace gsr::dem
