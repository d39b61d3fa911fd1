#include "crosscheck/head_on_exact.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace gsr::crosscheck {

namespace {

[[noreturn]] void not_head_on(const std::string& what, double v) {
  throw Error::input("not a head-on collision starting at contact: " + what,
                     {"", "two-disc setup", std::to_string(v), "a head-on pair touching at t = 0"});
}

}  // namespace

HeadOnExact::HeadOnExact(const TwoDiscSetup& setup) : model_(setup) {
  if (setup.contact.normal_law != 0)  // the closed form is the damped linear oscillator's
    throw Error::input("the closed-form head-on collision is the linear spring's",
                       {"", "contact.normal_law", std::string(dem::normal_law_name(setup.contact.normal_law)),
                        "linear"});
  const auto y = model_.initial_state();
  const PairKinematics k = model_.kinematics(y.data());
  const double rsum = setup.radius[0] + setup.radius[1];
  if (std::fabs(k.delta) > 1e-12 * rsum) not_head_on("the discs do not touch", k.delta);
  if (!(k.vn < 0.0)) not_head_on("the discs do not approach", k.vn);
  if (std::fabs(k.vt_centres) > 1e-12 * std::fabs(k.vn))
    not_head_on("tangential relative velocity", k.vt_centres);
  if (setup.disc[0].omega != 0.0 || setup.disc[1].omega != 0.0)
    not_head_on("spinning discs", setup.disc[0].omega != 0.0 ? setup.disc[0].omega : setup.disc[1].omega);

  nx_ = k.nx;
  ny_ = k.ny;
  u0_ = -k.vn;
  const double k_n = setup.contact.k_n, m = model_.reduced_mass();
  omega_ = std::sqrt(k_n / m);
  zeta_ = model_.damping() / (2.0 * std::sqrt(k_n * m));
  if (zeta_ > 1.0 + 1e-12) not_head_on("overdamped pair (zeta > 1)", zeta_);
  if (zeta_ > 1.0 - 1e-12) {
    zeta_ = 1.0;
    // k_n delta + c delta' = m u0 w e^{-w t} (2 - w t).
    t_clip_ = 2.0 / omega_;
  } else {
    // k_n delta + c delta' is proportional to A sin(wd t) + B cos(wd t), B > 0: its first
    // zero is at wd t = atan2(B, -A), in (0, pi].
    const double wd = omega_ * std::sqrt(1.0 - zeta_ * zeta_);
    const double a = omega_ * omega_ * (1.0 - 2.0 * zeta_ * zeta_) / wd, b = 2.0 * zeta_ * omega_;
    t_clip_ = std::atan2(b, -a) / wd;
  }
  oscillator(t_clip_, delta_clip_, rate_clip_);
  t_sep_ = t_clip_ + delta_clip_ / -rate_clip_;

  const double m0 = model_.mass(0), m1 = model_.mass(1), total = m0 + m1;
  const DiscState &d0 = setup.disc[0], &d1 = setup.disc[1];
  cmx_ = (m0 * d0.x + m1 * d1.x) / total;
  cmy_ = (m0 * d0.y + m1 * d1.y) / total;
  cvx_ = (m0 * d0.vx + m1 * d1.vx) / total;
  cvy_ = (m0 * d0.vy + m1 * d1.vy) / total;
}

void HeadOnExact::oscillator(double t, double& delta, double& rate) const {
  if (zeta_ == 1.0) {
    const double e = std::exp(-omega_ * t);
    delta = u0_ * t * e;
    rate = u0_ * (1.0 - omega_ * t) * e;
    return;
  }
  const double wd = omega_ * std::sqrt(1.0 - zeta_ * zeta_);
  const double e = std::exp(-zeta_ * omega_ * t), s = std::sin(wd * t), c = std::cos(wd * t);
  delta = u0_ / wd * e * s;
  rate = u0_ * e * (c - zeta_ * omega_ / wd * s);
}

double HeadOnExact::overlap(double t) const {
  double delta = 0.0, rate = 0.0;
  if (t <= t_clip_) {
    oscillator(t, delta, rate);
    return delta;
  }
  return delta_clip_ + rate_clip_ * (t - t_clip_);
}

double HeadOnExact::overlap_rate(double t) const {
  double delta = 0.0, rate = 0.0;
  if (t <= t_clip_) {
    oscillator(t, delta, rate);
    return rate;
  }
  return rate_clip_;
}

double HeadOnExact::normal_force(double t) const {
  if (t >= t_clip_) return 0.0;
  return model_.setup().contact.k_n * overlap(t) + model_.damping() * overlap_rate(t);
}

std::array<DiscState, 2> HeadOnExact::state(double t) const {
  const TwoDiscSetup& s = model_.setup();
  const double m0 = model_.mass(0), m1 = model_.mass(1), total = m0 + m1;
  const double d = s.radius[0] + s.radius[1] - overlap(t);  // centre distance
  const double d_rate = -overlap_rate(t);
  const double cx = cmx_ + cvx_ * t, cy = cmy_ + cvy_ * t;
  std::array<DiscState, 2> out;
  out[0] = {cx - m1 / total * d * nx_, cy - m1 / total * d * ny_, s.disc[0].theta,
            cvx_ - m1 / total * d_rate * nx_, cvy_ - m1 / total * d_rate * ny_, 0.0};
  out[1] = {cx + m0 / total * d * nx_, cy + m0 / total * d * ny_, s.disc[1].theta,
            cvx_ + m0 / total * d_rate * nx_, cvy_ + m0 / total * d_rate * ny_, 0.0};
  return out;
}

}  // namespace gsr::crosscheck
