# Benchmark programs (not tests): bench/README.md.
add_executable(dem_window dem_window.cpp)
target_link_libraries(dem_window PRIVATE gsr_formats gsr_dem gsr_core)

add_executable(dem_settle dem_settle.cpp)
target_link_libraries(dem_settle PRIVATE gsr_formats gsr_dem gsr_core)
target_compile_definitions(dem_settle PRIVATE GSR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The stability map (docs/stability.md): derived limits and measured blow-up.
add_executable(stability_map stability_map.cpp)
target_link_libraries(stability_map PRIVATE gsr_formats gsr_dem gsr_core)

# The speed-vs-accuracy chart (docs/speed-accuracy.md).
add_executable(speed_accuracy speed_accuracy.cpp)
target_link_libraries(speed_accuracy PRIVATE gsr_formats gsr_response gsr_crosscheck gsr_dem gsr_core)

# Gear and velocity Verlet against CVODE on an overload of a ci packing (docs/crosscheck.md).
add_executable(cvode_overload cvode_overload.cpp)
target_link_libraries(cvode_overload PRIVATE gsr_formats gsr_crosscheck gsr_response gsr_dem gsr_core)

# The injection experiment that calibrates the fits' error bars (docs/error-calibration.md).
add_executable(error_calibration error_calibration.cpp)
target_link_libraries(error_calibration PRIVATE gsr_formats gsr_analysis gsr_core)
