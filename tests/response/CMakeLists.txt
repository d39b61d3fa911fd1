gsr_add_doctest(response_tests SOURCES test_static_network.cpp test_overload.cpp
                LIBS gsr_response NO_FMA_TOO)
target_include_directories(response_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/dem)
