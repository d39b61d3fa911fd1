# The engine against the CVODE reference and the closed-form head-on collision.
gsr_add_doctest(crosscheck_tests
  SOURCES test_two_disc.cpp test_hertz_collision.cpp
  LIBS gsr_crosscheck)

# The engine against CVODE on an overload of a small settled packing (fixed network,
# event-free window).
gsr_add_doctest(crosscheck_packing_tests
  SOURCES test_packing_overload.cpp test_contact_law_cases_models.cpp
  LIBS gsr_crosscheck gsr_response)
target_include_directories(crosscheck_packing_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/dem)
