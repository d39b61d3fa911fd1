cmake_minimum_required(VERSION 3.25)
# C is enabled because FindHDF5 try-compiles a C program.
project(granular_stress_response VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GSR_WERROR "Treat compiler warnings as errors (on in CI)" OFF)

# Reproducibility rules (docs/reproducibility.md): no FMA contraction, no fast-math,
# no -march=native. -fno-math-errno changes no bits and lets sqrt inline.
add_compile_options(-ffp-contract=off -fno-math-errno -Wall -Wextra)
# Designated initializers leave fields at their defaults on purpose; g++ 12 warns anyway.
add_compile_options(-Wno-missing-field-initializers)
# g++ 12 reports false -Wrestrict positives inside std::string (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()
if(GSR_WERROR)
  add_compile_options(-Werror)
endif()
# AddressSanitizer and UndefinedBehaviorSanitizer (make -f Makefile.pipeline sanitize): the
# same optimisation, so the same numbers; any error stops the program.
option(GSR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(GSR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
# The static solve's sparse LU with Eigen's scalar kernels (lib/response/sparse_lu.hpp):
# the same bits on x86-64 and aarch64, those golden/ pins. OFF: Eigen's vectorised
# kernels, whose last bits depend on the vector width (SSE2 and NEON differ).
option(GSR_PORTABLE_SOLVE "Build the static solve's sparse LU with scalar kernels" ON)
# The readers' fuzzers (tests/fuzz): clang's libFuzzer, coverage instrumentation in every
# library, AddressSanitizer and UndefinedBehaviorSanitizer.
option(GSR_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)
if(GSR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GSR_FUZZ needs clang (CXX=clang++): libFuzzer is clang's")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense sunmatrixsparse sunlinsolklu)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(doctest REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)
include(doctest)

# The program version recorded in every artifact: git describe of the last commit that
# touched the program's sources (see cmake/program_version.cmake). Regenerated at every
# build; the header only changes (and triggers recompiles) when the version does.
add_custom_target(gsr_program_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUTPUT=${CMAKE_BINARY_DIR}/generated/gsr/program_version.hpp
          -DPROJECT_VERSION=${PROJECT_VERSION}
          -P ${CMAKE_SOURCE_DIR}/cmake/program_version.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/gsr/program_version.hpp
  COMMENT "Checking program version")

enable_testing()
add_subdirectory(lib)
add_subdirectory(stages)
add_subdirectory(tests)

# Benchmarks (programs, not tests): bench/README.md
option(GSR_BENCH "Build the benchmark programs in bench/" ON)
if(GSR_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
