#include "crosscheck/spring_bias.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace gsr::crosscheck {

SpringBias spring_bias(const TwoDiscSetup& setup, double dt, double t_end, std::size_t samples,
                       const CvodeSettings& settings) {
  if (!(t_end > 0.0) || !(dt > 0.0) || samples < 2)
    throw Error::input("spring bias: need dt > 0, t_end > 0 and at least 2 samples",
                       {"", "t_end", std::to_string(t_end), "> 0"});
  const TwoDiscModel model(setup);
  // A first pass finds the regime changes; the second samples them too, so that a stick
  // phase's starting v_t is read at its start and not one grid spacing late.
  const CvodeTrajectory pass1 = integrate_cvode(setup, {t_end}, settings);
  std::vector<double> times;
  for (std::size_t k = 0; k < samples; ++k) times.push_back(t_end * double(k) / double(samples - 1));
  std::vector<double> stick_starts{0.0};
  for (const RegimeChange& c : pass1.changes) {
    if (c.t >= t_end) continue;
    times.push_back(c.t);
    if (c.to == Regime::stick) stick_starts.push_back(c.t);
  }
  std::sort(times.begin(), times.end());
  const CvodeTrajectory ref = integrate_cvode(setup, times, settings);

  const double k_t = setup.contact.k_t;
  SpringBias b;
  b.dt = dt;
  // Impulses of the force error on disc 1 and of the torque errors; m* the same weighted
  // by (t_end - t), which is what they add to the positions at t_end.
  double jx = 0.0, jy = 0.0, l0 = 0.0, l1 = 0.0, mx = 0.0, my = 0.0, m0 = 0.0, m1 = 0.0;
  double prev_fx = 0.0, prev_fy = 0.0, prev_t0 = 0.0, prev_t1 = 0.0, prev_vt = 0.0;
  double vt_start = 0.0;
  bool prev_stick = false;
  for (std::size_t k = 0; k < ref.samples.size(); ++k) {
    const TrajectorySample& s = ref.samples[k];
    const auto y = model.state_vector(s.disc, s.xi);
    const PairKinematics kin = model.kinematics(y.data());
    const bool stick = s.regime == Regime::stick;
    if (stick && !prev_stick) {
      // Phase start: v_t at the last change into stick, interpolated between the samples
      // around it (one of which is at the change time).
      const auto it = std::upper_bound(stick_starts.begin(), stick_starts.end(), s.t);
      const double t_a = it == stick_starts.begin() ? 0.0 : *(it - 1);
      vt_start = kin.vt;
      if (k > 0 && s.t > ref.samples[k - 1].t) {
        const double t_prev = ref.samples[k - 1].t;
        const double w = std::clamp((t_a - t_prev) / (s.t - t_prev), 0.0, 1.0);
        vt_start = prev_vt + w * (kin.vt - prev_vt);
      }
    }
    const double dxi = stick ? 0.5 * dt * (kin.vt - vt_start) : 0.0;
    const double dft = -k_t * dxi;  // error of f_t (engine - reference)
    const double fx = -dft * kin.ny, fy = dft * kin.nx;  // along t = (-n_y, n_x), on disc 1
    const double tq0 = -kin.arm0 * dft, tq1 = -kin.arm1 * dft;
    if (k > 0) {
      const double h = s.t - ref.samples[k - 1].t;
      const double w = t_end - s.t, wp = t_end - ref.samples[k - 1].t;
      jx += 0.5 * h * (fx + prev_fx);
      jy += 0.5 * h * (fy + prev_fy);
      l0 += 0.5 * h * (tq0 + prev_t0);
      l1 += 0.5 * h * (tq1 + prev_t1);
      mx += 0.5 * h * (w * fx + wp * prev_fx);
      my += 0.5 * h * (w * fy + wp * prev_fy);
      m0 += 0.5 * h * (w * tq0 + wp * prev_t0);
      m1 += 0.5 * h * (w * tq1 + wp * prev_t1);
      if (stick && prev_stick) b.stick_time += h;
    }
    prev_fx = fx;
    prev_fy = fy;
    prev_t0 = tq0;
    prev_t1 = tq1;
    prev_vt = kin.vt;
    prev_stick = stick;
  }
  b.dvx = {-jx / model.mass(0), jx / model.mass(1)};
  b.dvy = {-jy / model.mass(0), jy / model.mass(1)};
  b.domega = {l0 / model.inertia(0), l1 / model.inertia(1)};
  b.dx = {-mx / model.mass(0), mx / model.mass(1)};
  b.dy = {-my / model.mass(0), my / model.mass(1)};
  b.dtheta = {m0 / model.inertia(0), m1 / model.inertia(1)};
  return b;
}

}  // namespace gsr::crosscheck
