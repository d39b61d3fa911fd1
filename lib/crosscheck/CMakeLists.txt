# Cross-checks of the DEM engine against an independent reference integrator: the
# two-disc collision with SUNDIALS CVODE and root finding at every discontinuity of the
# contact law, the closed-form head-on collision, and the engine run on the same setup;
# the overload of a settled packing on its fixed contact network (CVODE vs the engine).
add_library(gsr_crosscheck STATIC
  sundials_session.cpp
  two_disc_model.cpp
  two_disc_cvode.cpp
  two_disc_engine.cpp
  head_on_exact.cpp
  spring_bias.cpp
  packing_model.cpp
  packing_cvode.cpp
  packing_engine.cpp)
target_include_directories(gsr_crosscheck PUBLIC ${CMAKE_SOURCE_DIR}/lib)
# SUNDIALS is found once, in the top CMakeLists.txt; its config defines every installed
# component's target, the sparse matrix and KLU solver (packing_cvode) included.
target_link_libraries(gsr_crosscheck
  PUBLIC gsr_dem gsr_core
  PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
          SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsolklu)
