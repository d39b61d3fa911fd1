# The five equilibrium tests and the relaxation loop.
add_library(gsr_equilibrium STATIC criteria.cpp relax.cpp microstructure_output.cpp)
target_include_directories(gsr_equilibrium PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(gsr_equilibrium PUBLIC gsr_dem gsr_analysis gsr_artifact gsr_core)
