# Preparation protocols (rain-like, grain-by-grain) and the workflow -> engine model.
add_library(gsr_prep STATIC model.cpp bottom_line.cpp rain_like.cpp grain_by_grain.cpp held_pile.cpp placement.cpp
            protocols.cpp)
target_include_directories(gsr_prep PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(gsr_prep PUBLIC gsr_dem gsr_core)
