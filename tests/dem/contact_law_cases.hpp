// The table of contact-law cases, tests/data/contact_law_cases.yaml (written by
// contact_law_cases.py from the physics stated in lib/dem/contact_law.cpp), read into
// plain structs for the tests that run it against each implementation of the law.
//
// Tolerance: every result must match to 1e-12 of its scale, the largest term entering it
// (k_n delta, c |v_rel|, k_t |xi|, mu N; times max R for torques; the spring's own terms
// for xi), which the script writes with the case. The script's values are exact to 60
// digits, rounded once; the C++ rounds at every operation and in its own order (1/d then
// products where the script divides, delta = R_i + R_j - d after a rounded square root, c
// from a double pi), which costs a few 1e-14 of the scale (the tests print the largest
// difference seen). 1e-12 leaves a margin for other compilers and libm paths and is still
// far below the effect of a wrong term (arms R - delta/3 for R - delta/2 change the torques
// by some 1e-3 of their scale).
#pragma once

#include <doctest/doctest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/state.hpp"

namespace gsr::dem::test {

inline constexpr double kLawRelTolerance = 1e-12;

struct CaseDisc {
  double x = 0.0, y = 0.0, vx = 0.0, vy = 0.0, w = 0.0, R = 0.0;
  bool fixed = false;
};

// The outcome of one evaluation (see the YAML header), and intermediate values.
struct CaseExpected {
  bool touching = true;
  double fx = 0.0, fy = 0.0, torque_i = 0.0, torque_j = 0.0;
  double f_n = 0.0, f_t = 0.0, xi = 0.0;
  bool sliding = false;
  double vt_previous = 0.0;  // the record's v_t(t) after the evaluation (trapezoid spring)
  double delta = 0.0, c = 0.0, v_n = 0.0, v_t = 0.0;
  bool clipped = false;
  double xi_advanced = 0.0;          // the spring after v_t dt_inc, before the cap
  double f_t_trial = 0.0;            // -k_t xi_advanced
  double f_t_cap = 0.0;              // mu N
  double force_scale = 0.0, torque_scale = 0.0, spring_scale = 0.0;
  // The static network's frozen regimes (cases at rest, either lever arm):
  // the same f_n, f_t held at the spring force or at +mu N, -mu N.
  struct Frozen {
    double fx = 0.0, fy = 0.0, torque_i = 0.0, torque_j = 0.0, f_t = 0.0;
  };
  bool has_frozen = false;
  Frozen stick, slide_plus, slide_minus;
};

struct LawCase {
  std::string name, why;
  ContactCoefficients params;  // switches and constants; the damping choice below
  double density = 1.0;
  std::string damping_kind;  // "c", "zeta" or "gamma_n"
  double damping_value = 0.0;
  CaseDisc disc[2];  // i, j
  double shift = 0.0, xi = 0.0, dt_inc = 0.0;
  double vt_previous = 0.0;  // the record's v_t(t) before the evaluation
  bool touching = true;      // the record's flag before the evaluation
  CaseExpected expected;

  bool at_rest() const {
    for (const CaseDisc& d : disc)
      if (d.vx != 0.0 || d.vy != 0.0 || d.w != 0.0) return false;
    return true;
  }
  bool midpoint_lever() const { return params.lever == LeverArm::overlap_midpoint; }
  // The engine's default spring update; the continuous-time models and the static network
  // have no step, so the trapezoid cases are the engine's alone.
  bool rectangle_spring() const { return params.tangential_spring == TangentialSpring::rectangle; }
  bool any_fixed() const { return disc[0].fixed || disc[1].fixed; }
  // The damping coefficient c of the pair, by the library's own rule for zeta and gamma_n.
  double pair_damping() const {
    if (damping_kind == "c") return damping_value;
    const double m_i = density * pi * disc[0].R * disc[0].R;
    const double m_j = density * pi * disc[1].R * disc[1].R;
    return damping_coefficient(params, effective_mass(m_i, disc[0].fixed, m_j, disc[1].fixed));
  }
};

inline std::vector<LawCase> load_contact_law_cases() {
  const YAML::Node root = YAML::LoadFile(std::string(GSR_TEST_DATA_DIR) + "/contact_law_cases.yaml");
  std::vector<LawCase> cases;
  for (const YAML::Node& n : root["cases"]) {
    LawCase c;
    c.name = n["name"].as<std::string>();
    c.why = n["why"].as<std::string>();
    const YAML::Node law = n["law"];
    c.params.k_n = law["k_n"].as<double>();
    c.params.k_t = law["k_t"].as<double>();
    c.params.mu = law["mu"].as<double>();
    c.params.clip_normal = law["clip"].as<bool>();
    c.params.coulomb = law["coulomb"].as<std::string>() == "total" ? CoulombNormal::total : CoulombNormal::elastic;
    c.params.lever = law["lever"].as<std::string>() == "midpoint" ? LeverArm::overlap_midpoint : LeverArm::radius;
    c.params.tangential_spring = law["tangential_spring"].as<std::string>() == "trapezoid"
                                     ? TangentialSpring::trapezoid
                                     : TangentialSpring::rectangle;
    const std::string normal = law["normal_law"].as<std::string>();
    const auto law_index = normal_law_index(normal);
    REQUIRE_MESSAGE(law_index.has_value(), "unknown normal law " << normal);
    c.params.normal_law = *law_index;
    const std::string tangential = law["tangential_law"] ? law["tangential_law"].as<std::string>() : "linear";
    const auto tangential_index = part_index(TangentialLaws{}, tangential);
    REQUIRE_MESSAGE(tangential_index.has_value(), "unknown tangential law " << tangential);
    c.params.tangential_law = *tangential_index;
    c.density = law["density"].as<double>();
    REQUIRE(law["damping"].size() == 1);
    const auto damping = *law["damping"].begin();
    c.damping_kind = damping.first.as<std::string>();
    c.damping_value = damping.second.as<double>();
    if (c.damping_kind == "zeta") {
      c.params.damping = DampingModel::pair_ratio;
      c.params.zeta = c.damping_value;
    } else if (c.damping_kind == "gamma_n") {
      c.params.damping = DampingModel::lammps_single;
      c.params.gamma_n = c.damping_value;
    } else {
      REQUIRE(c.damping_kind == "c");
      c.params.zeta = 0.0;  // unused: the record carries c
    }
    for (int k = 0; k < 2; ++k) {
      const YAML::Node d = n[k == 0 ? "disc_i" : "disc_j"];
      c.disc[k] = {d["x"].as<double>(), d["y"].as<double>(), d["vx"].as<double>(), d["vy"].as<double>(),
                   d["w"].as<double>(), d["R"].as<double>(), d["fixed"].as<bool>()};
      // The engine's fixed discs never move; the table keeps to that.
      if (c.disc[k].fixed) REQUIRE((c.disc[k].vx == 0.0 && c.disc[k].vy == 0.0 && c.disc[k].w == 0.0));
    }
    c.shift = n["shift"].as<double>();
    c.xi = n["xi"].as<double>();
    c.dt_inc = n["dt_inc"].as<double>();
    c.vt_previous = n["vt_previous"].as<double>();
    c.touching = n["touching"].as<bool>();
    const YAML::Node e = n["expected"];
    CaseExpected& x = c.expected;
    x.touching = e["touching"].as<bool>();
    x.fx = e["fx"].as<double>();
    x.fy = e["fy"].as<double>();
    x.torque_i = e["torque_i"].as<double>();
    x.torque_j = e["torque_j"].as<double>();
    x.f_n = e["f_n"].as<double>();
    x.f_t = e["f_t"].as<double>();
    x.xi = e["xi"].as<double>();
    x.sliding = e["sliding"].as<bool>();
    x.vt_previous = e["vt_previous"].as<double>();
    if (x.touching) {
      x.delta = e["delta"].as<double>();
      x.c = e["c"].as<double>();
      x.v_n = e["v_n"].as<double>();
      x.v_t = e["v_t"].as<double>();
      x.clipped = e["clipped"].as<bool>();
      x.xi_advanced = e["xi_advanced"].as<double>();
      x.f_t_trial = e["f_t_trial"].as<double>();
      x.f_t_cap = e["f_t_cap"].as<double>();
      x.force_scale = e["scale"]["force"].as<double>();
      x.torque_scale = e["scale"]["torque"].as<double>();
      x.spring_scale = e["scale"]["spring"].as<double>();
      if (const YAML::Node f = e["frozen"]) {
        x.has_frozen = true;
        auto read = [](const YAML::Node& r) {
          return CaseExpected::Frozen{r["fx"].as<double>(), r["fy"].as<double>(), r["torque_i"].as<double>(),
                                      r["torque_j"].as<double>(), r["f_t"].as<double>()};
        };
        x.stick = read(f["stick"]);
        x.slide_plus = read(f["slide_plus"]);
        x.slide_minus = read(f["slide_minus"]);
      }
    }
    cases.push_back(c);
  }
  return cases;
}

// A double with all its digits, for failure messages.
inline std::string digits(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// The largest |actual - expected| / scale seen by CHECK_LAW_VALUE since the last reset,
// reported by the tests to show the margin under the tolerance.
inline double& worst_law_error() {
  static double worst = 0.0;
  return worst;
}
inline void note_law_error(double actual, double expected, double scale) {
  if (scale > 0.0) worst_law_error() = std::max(worst_law_error(), std::fabs(actual - expected) / scale);
}

// |actual - expected| <= kLawRelTolerance * scale (scale 0: exact).
#define CHECK_LAW_VALUE(what, actual, expected_value, scale)                                        \
  do {                                                                                              \
    const double law_actual_ = (actual), law_expected_ = (expected_value), law_scale_ = (scale);    \
    INFO(what << ": got " << ::gsr::dem::test::digits(law_actual_) << ", expected "                 \
              << ::gsr::dem::test::digits(law_expected_) << ", scale "                              \
              << ::gsr::dem::test::digits(law_scale_));                                             \
    ::gsr::dem::test::note_law_error(law_actual_, law_expected_, law_scale_);                       \
    CHECK(std::fabs(law_actual_ - law_expected_) <= ::gsr::dem::test::kLawRelTolerance * law_scale_); \
  } while (0)

}  // namespace gsr::dem::test
