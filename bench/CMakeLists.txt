# Benchmark programs (not tests): bench/README.md.
add_executable(dem_window dem_window.cpp)
target_link_libraries(dem_window PRIVATE gsr_dem gsr_core)

add_executable(dem_settle dem_settle.cpp)
target_link_libraries(dem_settle PRIVATE gsr_dem gsr_core)
target_compile_definitions(dem_settle PRIVATE GSR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
