// Isotropic linear elasticity of a layer 0 < z < h loaded by a point force at its free top
// surface and clamped (u = 0) at its bottom: the bottom stress profiles the paper fits to
// the granular data (Atman et al. 2005, "Comparison with isotropic elasticity").
// Derivation, conventions and checks: docs/elastic-theory.md.
//
// Conventions (see the doc, section 1):
//  - x horizontal, z measured DOWNWARD from the free top (z = 0) to the bottom (z = h).
//  - The point force F0 acts on the top surface at x = 0, at angle theta from the
//    vertical: components F_x = F0 sin(theta) (towards +x), F_z = F0 cos(theta) (downward).
//  - BottomStress is the force per unit length that the layer EXERTS ON THE BOTTOM:
//    sigma_zz = its downward component (compression positive), sigma_xz = its
//    x-component. Hence integral sigma_zz dx = F0 cos(theta) and integral sigma_xz dx =
//    F0 sin(theta): the same sign as "sum of the forces on the bottom grains", with the
//    vertical component counted positive downward.
//  - InteriorStress is the ordinary Cauchy stress inside the layer, TENSION positive,
//    with the same axes (so a vertical push gives sigma_zz < 0 inside).
//  - ElasticLayer::nu is the PLANE-STRAIN (three-dimensional) Poisson ratio; the equations
//    depend on it only through kappa = 3 - 4 nu. For an intrinsically two-dimensional
//    medium (disc packing) with 2D Poisson ratio nu_2d use nu_from_nu_2d (nu = nu_2d/(1+nu_2d)).
//
// Reproducibility: exp, expm1, sin, cos are SLEEF's scalar u10 purec functions; all sums
// are plain loops in a fixed order; results do not depend on the CPU's FMA support.
#pragma once

#include <span>
#include <vector>

namespace gsr::analysis {

struct ElasticLayer {
  double nu;  // plane-strain Poisson ratio, -1 < nu <= 0.5
  double h;   // thickness, > 0
};

struct BottomStress {
  double sigma_zz;  // downward force per length on the bottom (compression positive)
  double sigma_xz;  // x-force per length on the bottom
};

struct InteriorStress {  // Cauchy stress, tension positive, z downward
  double sigma_xx;
  double sigma_zz;
  double sigma_xz;
};

// Kolosov constant of plane strain, kappa = 3 - 4 nu.
double kolosov_kappa(double nu);
// Plane-strain Poisson ratio <-> intrinsic 2D Poisson ratio: nu_2d = nu / (1 - nu).
double nu_2d_from_nu(double nu);
double nu_from_nu_2d(double nu_2d);

// Real bottom kernels at t = q h for a unit load density cos(q x) on the top surface
// (doc eq. (K)). A vertical load density cos(qx) gives on the bottom
//   sigma_zz = zz_v cos(qx), sigma_xz = xz_v sin(qx);
// a horizontal (+x) load density cos(qx) gives
//   sigma_zz = zz_h sin(qx), sigma_xz = xz_h cos(qx).
// zz_v(0) = xz_h(0) = 1, xz_v(0) = zz_h(0) = 0. Valid for any t >= 0, never overflows.
struct BottomKernels {
  double zz_v, xz_v, zz_h, xz_h;
};
BottomKernels bottom_kernels(double nu, double t);

// Bottom stress at horizontal distance x from the load, averaged over the window
// [x - window/2, x + window/2] (window = 0: point value). period > 0: horizontally
// periodic layer of that period (Fourier series); period = 0 or +infinity: infinite
// layer (Fourier integral, composite Gauss-Legendre). Throws gsr::Error (bad input) on
// invalid parameters.
BottomStress bottom_stress(const ElasticLayer& layer, double theta_rad, double F0, double x,
                           double window, double period);
std::vector<BottomStress> bottom_stress(const ElasticLayer& layer, double theta_rad, double F0,
                                        std::span<const double> x, double window, double period);

// Stress inside the layer at (x, z), 0 < z <= h, point values (no window). Same
// period convention. The series/integral converges like exp(-q z): slow for z << h.
InteriorStress interior_stress(const ElasticLayer& layer, double theta_rad, double F0, double x,
                               double z, double period);

// Flamant: point force on the surface of the elastic half-plane z > 0, stress at (x, z),
// same force and sign conventions as above (tension positive). Independent of nu.
InteriorStress flamant(double theta_rad, double F0, double x, double z);

}  // namespace gsr::analysis
