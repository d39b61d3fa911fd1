# Cross build for aarch64 with Debian 12's g++-aarch64-linux-gnu against the arm64
# libraries that scripts/aarch64-sysroot.sh unpacks into GSR_SYSROOT (environment); the
# executables run under qemu-aarch64 (make -f Makefile.pipeline check-aarch64).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(GSR_SYSROOT "$ENV{GSR_SYSROOT}")
if(NOT GSR_SYSROOT)
  message(FATAL_ERROR "GSR_SYSROOT names no folder: run scripts/aarch64-sysroot.sh FOLDER and set GSR_SYSROOT=FOLDER")
endif()
set(CMAKE_FIND_ROOT_PATH "${GSR_SYSROOT}")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(sysroot_includes "-isystem ${GSR_SYSROOT}/usr/include -isystem ${GSR_SYSROOT}/usr/include/aarch64-linux-gnu")
set(CMAKE_C_FLAGS_INIT "${sysroot_includes}")
set(CMAKE_CXX_FLAGS_INIT "${sysroot_includes}")
set(lib "${GSR_SYSROOT}/usr/lib/aarch64-linux-gnu")
set(CMAKE_EXE_LINKER_FLAGS_INIT
    "-L${lib} -Wl,-rpath-link,${lib}:${GSR_SYSROOT}/lib/aarch64-linux-gnu:${lib}/blas:${lib}/lapack:${lib}/openblas-pthread")
# HDF5's compiler wrapper would be the host's: name the serial library directly.
set(HDF5_C_COMPILER_EXECUTABLE "")
set(HDF5_C_INCLUDE_DIR "${GSR_SYSROOT}/usr/include/hdf5/serial" CACHE PATH "")
set(HDF5_C_LIBRARY_hdf5 "${lib}/hdf5/serial/libhdf5.so" CACHE FILEPATH "")
set(ENV{PKG_CONFIG_LIBDIR} "${lib}/pkgconfig:${GSR_SYSROOT}/usr/share/pkgconfig")
set(ENV{PKG_CONFIG_SYSROOT_DIR} "${GSR_SYSROOT}")
# Header-only libraries come from the host (the same files on every architecture).
set(Eigen3_DIR /usr/share/eigen3/cmake)
set(doctest_DIR /usr/lib/cmake/doctest)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L ${GSR_SYSROOT})
