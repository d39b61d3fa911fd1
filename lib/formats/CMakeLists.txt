# Every artifact format of the pipeline, written and read here with its dataset names:
# the engine state and model (deposit, packing), the response, the profile and the fit
# artifacts, a deposition's checkpoint, and the LAMMPS data files of the reference scene.
# The functions live in the namespace of the data they carry (dem, response, analysis,
# prep). docs/artifacts.md.
# The schemas and the one way to open an artifact are a library of their own, so that a
# tool that only checks artifacts (artifact-check) needs nothing of the physics.
add_library(gsr_schemas STATIC schemas.cpp)
target_include_directories(gsr_schemas PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(gsr_schemas PUBLIC gsr_artifact gsr_core)
add_library(gsr_formats STATIC engine_artifact.cpp lammps_data.cpp response_artifact.cpp profile_artifact.cpp
            response_profile.cpp stiffness_artifact.cpp checkpoint_file.cpp
            deposition_checkpoint.cpp relaxation_checkpoint.cpp)
target_include_directories(gsr_formats PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(gsr_formats PUBLIC gsr_schemas gsr_response gsr_analysis gsr_prep gsr_dem gsr_artifact gsr_core)
