// Closed-form solution of a head-on collision of two free discs that touch at t = 0:
// no spin and no tangential relative velocity, so the spring stays 0 and only the
// normal law acts. The overlap delta obeys the damped linear oscillator
//   m_eff delta'' = -k_n delta - c delta',  delta(0) = 0, delta'(0) = u0 > 0,
// until the clipping time, where k_n delta + c delta' = 0 (the total normal force
// reaches 0 before delta does); from then on the discs move freely (delta linear in t,
// contact gone when delta = 0). The centre of mass moves uniformly throughout.
#pragma once

#include <array>

#include "crosscheck/two_disc_model.hpp"

namespace gsr::crosscheck {

class HeadOnExact {
 public:
  // Throws gsr::Error::input if the discs do not touch at t = 0 (to 1e-12 of the radii),
  // do not approach, spin, move tangentially relative to each other, or if the damping
  // ratio exceeds 1 (the closed forms below cover zeta < 1 and zeta = 1).
  explicit HeadOnExact(const TwoDiscSetup& setup);

  double zeta() const { return zeta_; }
  double clip_time() const { return t_clip_; }
  double separation_time() const { return t_sep_; }  // delta back to 0
  double overlap(double t) const;
  double overlap_rate(double t) const;  // delta'
  std::array<DiscState, 2> state(double t) const;
  double normal_force(double t) const;  // clipped, on disc 1 along n

 private:
  // The oscillator branch (valid for 0 <= t <= t_clip).
  void oscillator(double t, double& delta, double& rate) const;

  TwoDiscModel model_;
  double nx_ = 1.0, ny_ = 0.0;
  double u0_ = 0.0, omega_ = 0.0, zeta_ = 0.0;
  double t_clip_ = 0.0, delta_clip_ = 0.0, rate_clip_ = 0.0, t_sep_ = 0.0;
  double cmx_ = 0.0, cmy_ = 0.0, cvx_ = 0.0, cvy_ = 0.0;  // centre of mass at t = 0, velocity
};

}  // namespace gsr::crosscheck
