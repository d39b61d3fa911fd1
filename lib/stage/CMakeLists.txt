add_library(gsr_stage STATIC scaffold.cpp log.cpp progress.cpp checkpoint_options.cpp)
target_include_directories(gsr_stage PUBLIC ${CMAKE_SOURCE_DIR}/lib ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(gsr_stage PUBLIC gsr_core Boost::program_options)
add_dependencies(gsr_stage gsr_program_version)
