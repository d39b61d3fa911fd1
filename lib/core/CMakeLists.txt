add_library(gsr_core STATIC
  error.cpp
  sha256.cpp
  rng.cpp
  params.cpp
  workflow.cpp
  files.cpp
  eigen_blocking.cpp
  parallel.cpp)
target_include_directories(gsr_core PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(gsr_core PUBLIC yaml-cpp OpenSSL::Crypto PkgConfig::SLEEF Eigen3::Eigen)
