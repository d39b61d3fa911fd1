gsr_add_doctest(pipeline_tests SOURCES test_key_changes.cpp test_plan.cpp LIBS gsr_pipeline)
