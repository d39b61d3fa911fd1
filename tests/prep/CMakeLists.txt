gsr_add_doctest(prep_tests SOURCES test_prep.cpp test_protocols.cpp
                LIBS gsr_prep gsr_equilibrium NO_FMA_TOO)
