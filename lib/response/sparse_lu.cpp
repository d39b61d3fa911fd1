#include "response/sparse_lu.hpp"

#include <mutex>
#include <string>

#include "core/eigen_blocking.hpp"
#include "core/error.hpp"

// Nothing above includes Eigen: from here on, with GSR_PORTABLE_SOLVE, the name Eigen
// means a namespace of this unit alone, compiled without SIMD kernels.
#if defined(GSR_PORTABLE_SOLVE)
#define EIGEN_DONT_VECTORIZE
#define Eigen gsr_scalar_eigen
#endif
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

namespace gsr::response {

namespace {

// The blocking pinned before the first dense product (core/eigen_blocking.hpp). Under
// GSR_PORTABLE_SOLVE this unit's Eigen is its own and is pinned here, once; otherwise it is
// the program's one Eigen, pinned once for all (a test may then set other sizes after the
// pin, to show that they would change bits).
void pin_this_units_blocking() {
#if defined(GSR_PORTABLE_SOLVE)
  static std::once_flag once;
  std::call_once(once, [] { Eigen::setCpuCacheSizes(pinned_l1_cache, pinned_l2_cache, pinned_l3_cache); });
#else
  pin_eigen_blocking();
#endif
}

}  // namespace

struct SparseLu::Impl {
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
};

SparseLu::SparseLu(std::int64_t n, const int* starts, const int* rows, const double* values)
    : impl_(std::make_unique<Impl>()) {
  pin_this_units_blocking();
  const Eigen::Map<const Eigen::SparseMatrix<double>> a(n, n, starts[n], starts, rows, values);
  impl_->lu.compute(a);
  if (impl_->lu.info() != Eigen::Success)
    throw SingularNetwork("the stiffness matrix of the contact network is singular (" + impl_->lu.lastErrorMessage() +
                          "): a grain or a group of grains is not held by its contacts");
}

SparseLu::~SparseLu() = default;

void SparseLu::set_cache_sizes_for_test(std::ptrdiff_t l1, std::ptrdiff_t l2, std::ptrdiff_t l3, bool after_pin) {
  if (after_pin) pin_this_units_blocking();
  Eigen::setCpuCacheSizes(l1, l2, l3);
}

void SparseLu::solve(std::vector<double>& rhs) const {
  Eigen::Map<Eigen::VectorXd> b(rhs.data(), static_cast<Eigen::Index>(rhs.size()));
  const Eigen::VectorXd x = impl_->lu.solve(b);
  b = x;
}

const char* SparseLu::kernels() {
#if defined(GSR_PORTABLE_SOLVE)
  return "scalar (portable)";
#else
  return "vectorised";
#endif
}

}  // namespace gsr::response
