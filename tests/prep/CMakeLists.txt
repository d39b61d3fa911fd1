gsr_add_doctest(prep_tests SOURCES test_prep.cpp test_protocols.cpp test_checkpoints.cpp
                LIBS gsr_prep gsr_equilibrium NO_FMA_TOO)
target_include_directories(prep_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/dem)
