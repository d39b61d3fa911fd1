# The response to a localized overload: static network (polish, linear solve), load
# points, the dynamic and static overload procedures, the stiffness of the network.
add_library(gsr_response STATIC affine_strain.cpp cell_pairs.cpp frictional_cell.cpp static_network.cpp static_finish.cpp sparse_lu.cpp load_points.cpp overload.cpp network_stiffness.cpp periodic_cell.cpp
            response_study.cpp)
# GSR_PORTABLE_SOLVE: the sparse LU with Eigen's scalar kernels, the same bits on every
# instruction set, the bits of golden/ (sparse_lu.hpp). Off: Eigen's SIMD kernels.
if(GSR_PORTABLE_SOLVE)
  set_source_files_properties(sparse_lu.cpp PROPERTIES COMPILE_DEFINITIONS GSR_PORTABLE_SOLVE)
endif()
target_include_directories(gsr_response PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(gsr_response PUBLIC gsr_equilibrium gsr_dem gsr_core Eigen3::Eigen)
