# Physics tests of the DEM engine (docs/dem-engine.md), and a small timing program.
gsr_add_doctest(dem_tests
  SOURCES test_contact_law.cpp test_integrator.cpp test_engine.cpp test_checkpoint.cpp
  LIBS gsr_dem
  NO_FMA_TOO)

# Not a test: ns per particle-step on a LAMMPS data file (default rl_N900_s1.data).
add_executable(dem_bench bench_dem.cpp)
target_link_libraries(dem_bench PRIVATE gsr_dem)
target_compile_definitions(dem_bench PRIVATE GSR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
