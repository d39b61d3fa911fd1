#pragma once
// The time step and mixing control of FIRE (Bitzek et al. 2006), shared by the periodic
// cell's minimisations with and without friction (periodic_cell.cpp, frictional_cell.cpp).

#include <algorithm>
#include <cstddef>

namespace gsr::response {

struct FireControl {
  double dt_max;
  double dt = 0.1 * dt_max, alpha = 0.1;
  std::size_t downhill = 0;  // steps of positive power in a row
  // After a step of positive power (the velocities mixed with alpha first): after five in
  // a row the step grows and the mixing weakens.
  void after_downhill() {
    if (++downhill > 5) {
      dt = std::min(1.1 * dt, dt_max);
      alpha *= 0.99;
    }
  }
  // After a step of negative power (the velocities zeroed): a shorter step, full mixing.
  void after_uphill() {
    dt *= 0.5;
    alpha = 0.1;
    downhill = 0;
  }
};

}  // namespace gsr::response
