// Particle state of the DEM engine: N polydisperse discs in a box periodic in x (width W)
// and open in y. Structure-of-arrays layout so that the integrator streams through memory
// and the contact loop touches only the arrays it needs.
//
// Dynamical variables are kept as the Gear scaled derivatives of each coordinate
// q in {x, y, theta}, with h the time step:
//   q[0] = q,  q[1] = h q',  q[2] = h^2 q'' / 2,  q[3] = h^3 q''' / 6.
// Velocity Verlet uses q[0..2] with the same meaning (q[3] stays 0). Storing scaled
// variables makes the Gear predictor a sequence of additions (no rounding from h).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gsr::dem {

inline constexpr double pi = 3.14159265358979323846;

using Derivatives = std::array<std::vector<double>, 4>;

struct ParticleState {
  // Static properties (set once per disc).
  std::vector<double> radius;
  std::vector<double> mass;         // rho * pi * R^2 (2D disc)
  std::vector<double> inertia;      // m R^2 / 2
  std::vector<double> inv_mass;     // 1/m, 0 for fixed grains (they never move)
  std::vector<double> inv_inertia;  // 1/I, 0 for fixed grains
  std::vector<std::uint8_t> fixed;  // 1: bottom grain, never moves, forces recorded
  std::vector<double> mobile;       // 1 - fixed as a factor, for branch-free (vectorised) loops

  // Dynamical variables: scaled derivatives (see above).
  Derivatives x, y, theta;

  std::size_t size() const { return radius.size(); }
  void resize(std::size_t n);
  // Sets radius, mass, inertia of disc i from its radius and the (2D) density.
  void set_disc(std::size_t i, double r, double density, bool is_fixed);
};

// Periodic in x with width W, open in y.
struct Box {
  double width = 0.0;
  // Brings x into [0, W) (rounding may leave x == W, which callers must accept).
  double wrap(double x) const;
};

// An initial condition in physical variables (what a preparation or a data file gives).
// Velocities of fixed discs are ignored.
struct Packing {
  double width = 0.0;  // periodic width W
  std::vector<double> x, y, theta, vx, vy, omega, radius;
  std::vector<std::uint8_t> fixed;
  std::size_t size() const { return radius.size(); }
  // Appends a disc; returns its index.
  std::size_t add(double r, double px, double py, bool is_fixed, double pvx = 0.0,
                  double pvy = 0.0, double pomega = 0.0, double ptheta = 0.0);
};

}  // namespace gsr::dem
