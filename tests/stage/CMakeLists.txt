gsr_add_doctest(stage_tests SOURCES test_progress.cpp LIBS gsr_stage)
