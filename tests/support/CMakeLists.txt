# Helpers of the tests themselves (not of the pipeline): an artifact as editable values.
add_library(gsr_test_support STATIC artifact_copy.cpp)
target_include_directories(gsr_test_support PUBLIC ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(gsr_test_support PUBLIC gsr_artifact)
