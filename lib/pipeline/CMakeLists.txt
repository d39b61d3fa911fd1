add_library(gsr_pipeline STATIC plan.cpp key_changes.cpp)
target_include_directories(gsr_pipeline PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(gsr_pipeline PUBLIC gsr_core)
