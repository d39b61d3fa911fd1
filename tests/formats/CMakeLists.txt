# The artifact formats: the engine state through an artifact bit for bit (both spring laws), a
# deposition's checkpoint file, the LAMMPS data reader.
gsr_add_doctest(formats_tests
  SOURCES test_engine_artifact.cpp test_lammps_data.cpp test_deposition_checkpoint.cpp
  LIBS gsr_formats gsr_test_support
  NO_FMA_TOO)
target_include_directories(formats_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/dem)
