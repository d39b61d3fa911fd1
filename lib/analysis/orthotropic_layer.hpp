// Orthotropic linear elasticity of a layer 0 < z < h with a vertical symmetry axis, in
// plane strain, loaded by a point force at its free top and clamped at its bottom,
// horizontally periodic: the anisotropic counterpart of elastic_layer.hpp, with the same
// geometry, load and sign conventions (BottomStress is the force per length the layer
// exerts on the bottom). Derivation and checks: docs/elastic-theory.md, section 11.
//
//   sigma_xx = C11 e_xx + C13 e_zz,  sigma_zz = C13 e_xx + C33 e_zz,  sigma_xz = 2 C55 e_xz.
//
// Only the ratios of the four constants enter the stresses of a traction problem on a
// clamped layer. Isotropic plane strain is C11 = C33 = lambda + 2 mu, C13 = lambda,
// C55 = mu (isotropic_constants).
//
// A stack of such layers (graded elasticity, one set of constants per layer, welded
// interfaces) is solved by the same recursion run through each layer in turn: section 13 of
// the doc. Across layers the constants must be in one unit (only all their ratios enter).
//
// Reproducibility: plain loops in a fixed order, SLEEF for sin and cos; no libm
// transcendental reaches a result.
#pragma once

#include <span>
#include <vector>

#include "analysis/elastic_layer.hpp"

namespace gsr::analysis {

struct OrthotropicConstants {
  double c11, c13, c33, c55;
};

struct OrthotropicLayer {
  OrthotropicConstants c;
  double h;  // thickness, > 0
};

// Whether the strain energy is positive definite: C11 > 0, C33 > 0, C55 > 0 and
// C11 C33 > C13^2 (false for any NaN).
bool is_positive_definite(const OrthotropicConstants& c);
// Throws gsr::Error::input unless the constants are finite and positive definite.
void check_positive_definite(const OrthotropicConstants& c);

// The plane-strain constants of an isotropic medium of Poisson ratio nu, with mu = 1.
OrthotropicConstants isotropic_constants(double nu);

// Decay rate p of the slowest Fourier mode through the layer: a mode of wavenumber q
// falls off like exp(-p q z). p = 1 for every isotropic medium.
double slowest_decay_rate(const OrthotropicConstants& c);

// The bottom kernels (same meaning as BottomKernels of elastic_layer.hpp) at
// t = n t1 for n = 1 .. count, in one sweep from the clamped bottom up.
std::vector<BottomKernels> orthotropic_kernels(const OrthotropicConstants& c, double t1, std::size_t count);

// The windowed bottom stress of the periodic layer (period > 0) at each x.
std::vector<BottomStress> bottom_stress(const OrthotropicLayer& layer, double theta_rad, double F0,
                                        std::span<const double> x, double window, double period);

// A stack of layers welded together, listed from the clamped bottom up (the first layer
// rests on the bottom, the last carries the load); its thickness is the sum of theirs.
using LayerStack = std::vector<OrthotropicLayer>;

// Throws gsr::Error::input unless the stack has a layer, every thickness is positive and
// finite and every layer's constants are positive definite.
void check_stack(const LayerStack& stack);

// The length over which the slowest mode of wavenumber q falls off by exp(-q L) through
// the stack: the sum of each layer's thickness times its slowest decay rate.
double decay_length(const LayerStack& stack);

// The bottom kernels of the stack for the modes q_n = 2 pi n / period, n = 1 .. count
// (each mode swept from the clamped bottom up through every layer). A stack of one layer
// gives orthotropic_kernels(c, 2 pi h / period, count) to round-off.
std::vector<BottomKernels> stack_kernels(const LayerStack& stack, double period, std::size_t count);

// The windowed bottom stress of the periodic stack (period > 0) at each x.
std::vector<BottomStress> bottom_stress(const LayerStack& stack, double theta_rad, double F0,
                                        std::span<const double> x, double window, double period);

}  // namespace gsr::analysis
