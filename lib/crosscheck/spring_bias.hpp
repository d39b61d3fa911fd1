// The leading-order error of the engine's incremental tangential spring, predicted from a
// reference trajectory. The engine advances the spring by the rectangle rule at the end of
// the step, xi += h v_t(t + h) (dem/contact_law.cpp), where the exact spring is the
// integral of v_t. Over a stick phase that began at t_a the stored spring is therefore
// ahead by
//   dxi(t) = (h/2) (v_t(t) - v_t(t_a)) + O(h^2),
// the tangential force is off by -k_t dxi, and the discs' velocities by its impulse. While
// sliding the force is mu f_n whatever the spring, so only stick phases contribute. This
// error is first order in h, while the Gear scheme's own error is third order on smooth
// stretches and second order at the kinks of the law: for a sticking contact it is the
// term that sets the size of the engine-reference difference at small dt.
#pragma once

#include <array>

#include "crosscheck/two_disc_cvode.hpp"

namespace gsr::crosscheck {

struct SpringBias {
  double dt = 0.0;
  // Predicted engine - reference at t_end: velocities, and the positions and angles they
  // displace (the impulse error weighted by the time left until t_end).
  std::array<double, 2> dvx{}, dvy{}, domega{};
  std::array<double, 2> dx{}, dy{}, dtheta{};
  double stick_time = 0.0;                        // total time spent sticking
};

// Integrates the bias with the trapezoid rule over `samples` reference samples on [0, t_end]
// (plus the regime-change times, so every stick phase starts exactly). Throws
// gsr::Error::input for t_end <= 0 or fewer than 2 samples.
SpringBias spring_bias(const TwoDiscSetup& setup, double dt, double t_end,
                       std::size_t samples = 4000, const CvodeSettings& settings = {});

}  // namespace gsr::crosscheck
