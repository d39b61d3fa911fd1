gsr_add_doctest(prep_tests SOURCES test_criteria.cpp test_prep.cpp test_protocols.cpp test_report.cpp
                LIBS gsr_prep gsr_equilibrium gsr_report NO_FMA_TOO)
