gsr_add_doctest(artifact_tests SOURCES test_artifact.cpp LIBS gsr_artifact)
