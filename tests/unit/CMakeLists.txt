gsr_add_doctest(core_tests SOURCES test_rng.cpp test_params.cpp LIBS gsr_core NO_FMA_TOO)
gsr_add_doctest(artifact_tests SOURCES test_artifact.cpp LIBS gsr_artifact)
gsr_add_doctest(stage_tests SOURCES test_progress.cpp LIBS gsr_stage)
gsr_add_doctest(pipeline_tests SOURCES test_key_changes.cpp LIBS gsr_pipeline)
