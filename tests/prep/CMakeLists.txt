gsr_add_doctest(prep_tests SOURCES test_criteria.cpp test_prep.cpp LIBS gsr_prep gsr_equilibrium NO_FMA_TOO)
