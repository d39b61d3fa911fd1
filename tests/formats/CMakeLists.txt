# The artifact formats: the engine state through an artifact bit for bit (both spring laws), the LAMMPS
# data reader.
gsr_add_doctest(formats_tests
  SOURCES test_engine_artifact.cpp test_lammps_data.cpp
  LIBS gsr_formats
  NO_FMA_TOO)
target_include_directories(formats_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/dem)
