# Elastic-layer theory for the fits of the bottom stress profiles (docs/elastic-theory.md).
add_library(gsr_analysis STATIC elastic_layer.cpp orthotropic_layer.cpp orthotropic_fit.cpp microstructure.cpp coarse_grain.cpp elastic_fit.cpp theory_profile.cpp
            bootstrap.cpp uncertainty.cpp verdict.cpp profile_peaks.cpp error_calibration.cpp preparation_fits.cpp)
target_include_directories(gsr_analysis PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(gsr_analysis PUBLIC gsr_core PkgConfig::SLEEF)
