#include "core/eigen_blocking.hpp"

#include <Eigen/Core>

#include <mutex>

namespace gsr {

void pin_eigen_blocking() {
  static std::once_flag once;
  std::call_once(once, [] { Eigen::setCpuCacheSizes(pinned_l1_cache, pinned_l2_cache, pinned_l3_cache); });
}

}  // namespace gsr
