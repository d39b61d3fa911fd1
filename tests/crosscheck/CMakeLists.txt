# The engine against the CVODE reference and the closed-form head-on collision.
gsr_add_doctest(crosscheck_tests
  SOURCES test_two_disc.cpp
  LIBS gsr_crosscheck)
