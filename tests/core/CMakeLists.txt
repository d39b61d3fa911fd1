gsr_add_doctest(core_tests SOURCES test_rng.cpp test_params.cpp test_parallel.cpp LIBS gsr_core NO_FMA_TOO)
