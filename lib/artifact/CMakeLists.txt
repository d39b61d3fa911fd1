add_library(gsr_artifact STATIC content.cpp hdf5_handle.cpp writer.cpp reader.cpp schema.cpp fingerprint.cpp)
target_include_directories(gsr_artifact PUBLIC ${CMAKE_SOURCE_DIR}/lib ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(gsr_artifact PUBLIC gsr_core HDF5::HDF5)
add_dependencies(gsr_artifact gsr_program_version)
