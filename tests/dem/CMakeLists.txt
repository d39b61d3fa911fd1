# Physics tests of the DEM engine (docs/dem-engine.md), and a small timing program.
gsr_add_doctest(dem_tests
  SOURCES test_contact_law.cpp test_contact_law_cases.cpp test_normal_laws.cpp test_integrator.cpp test_engine.cpp
  LIBS gsr_dem
  NO_FMA_TOO)
