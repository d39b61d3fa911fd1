# The DEM engine: state, contact law, neighbour list, integrator, time step, engine. It
# knows no file format (lib/formats writes and reads its state). See docs/dem-engine.md.
add_library(gsr_dem STATIC
  state.cpp
  contact_law.cpp
  neighbor_list.cpp
  integrator.cpp
  vector_width.cpp
  timestep.cpp
  engine.cpp
  retime.cpp)
target_include_directories(gsr_dem PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(gsr_dem PUBLIC gsr_core Eigen3::Eigen)
