gsr_add_doctest(report_tests SOURCES test_report.cpp test_gg_rl_claim.cpp test_graded_table.cpp LIBS gsr_report NO_FMA_TOO)
