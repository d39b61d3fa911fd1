// Weighted least-squares fit of orthotropic elasticity (orthotropic_layer.hpp) to measured
// bottom stress profiles, jointly over every load direction given: the three stiffness
// ratios C11/C33, C13/C33 and C55/C33 (only ratios enter the stresses), with the same
// chi^2 as the isotropic fit (elastic_fit.hpp: both components of every profile, each
// point weighted by its standard error).
#pragma once

#include <cstddef>
#include <vector>

#include "analysis/elastic_fit.hpp"
#include "analysis/fourier_series.hpp"
#include "analysis/orthotropic_layer.hpp"

namespace gsr::analysis {

// The theory of a set of profiles (one per direction), for many constants in a row: the
// trigonometric table of each profile's grid is computed once.
class OrthotropicProfiles {
 public:
  explicit OrthotropicProfiles(const std::vector<MeasuredProfile>& data);
  // Theory on profile k's grid, normalised by F0 (the numbers of bottom_stress).
  void evaluate(std::size_t k, const OrthotropicConstants& c, std::vector<double>& zz, std::vector<double>& xz);
  ChiSquare chi_square(const OrthotropicConstants& c);
  // The same for a stack of layers (graded elasticity), whose thicknesses add up to the
  // profile's h (to 1e-9 relative; else an input error).
  void evaluate(std::size_t k, const LayerStack& stack, std::vector<double>& zz, std::vector<double>& xz);

 private:
  // Profile k's windowed theory from the kernels of its modes n = 1 .. kernels.size().
  void synthesize(std::size_t k, const std::vector<BottomKernels>& kernels, std::vector<double>& zz,
                  std::vector<double>& xz);
  struct Kernels {
    bool valid = false;
    double h = 0.0, period = 0.0;
    OrthotropicConstants c{};
    std::vector<BottomKernels> kernels;
  };
  struct StackKernels {
    double period = 0.0;
    LayerStack stack;
    std::vector<BottomKernels> kernels;
  };
  const std::vector<MeasuredProfile>& data_;
  std::vector<fourier::PeriodicGrid> grids_;  // one per profile
  Kernels cache_;             // of the last medium evaluated
  StackKernels stack_cache_;  // of the last stack evaluated
};

struct OrthotropicFit {
  OrthotropicConstants c{};  // C33 = 1
  double chi2 = 0.0;
  std::size_t points = 0;
  double chi2_per_dof = 0.0;  // chi2 / (points - 3)
  std::size_t evaluations = 0;
  bool converged = false;     // the simplex shrank below its tolerance within the budget
};

// Nelder-Mead from `start` (any scale: it is divided by its C33) in the variables
// (ln C11, ln C55, artanh(C13 / sqrt(C11 C33))) with C33 = 1, which keep every trial
// constant positive definite.
OrthotropicFit fit_orthotropic(const std::vector<MeasuredProfile>& data, const OrthotropicConstants& start);

}  // namespace gsr::analysis
