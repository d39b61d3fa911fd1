# Unit and physics tests (doctest, one executable per concern, each test case registered
# with CTest) and command-line tests (exit codes and messages of the executables).
# tests/no_fma.sh runs a test under GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA, the setting
# that makes glibc's libm take its non-FMA code paths, after checking with the probe that
# the setting changes libm's results on this CPU (otherwise the test is skipped).
add_executable(libm_path_probe libm_path_probe.cpp)
set(GSR_NO_FMA ${CMAKE_SOURCE_DIR}/tests/no_fma.sh $<TARGET_FILE:libm_path_probe>)

# gsr_add_doctest(NAME SOURCES a.cpp b.cpp LIBS gsr_core ... [NO_FMA_TOO])
# NO_FMA_TOO registers the whole binary once more under glibc's non-FMA libm paths
# (tests/no_fma.sh): results must not change bits.
function(gsr_add_doctest name)
  cmake_parse_arguments(T "NO_FMA_TOO" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES} ${CMAKE_SOURCE_DIR}/tests/doctest_main.cpp)
  target_link_libraries(${name} PRIVATE ${T_LIBS} doctest::doctest)
  target_compile_definitions(${name} PRIVATE GSR_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
                                             GSR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  doctest_discover_tests(${name} PROPERTIES LABELS unit)
  if(T_NO_FMA_TOO)
    add_test(NAME ${name}.no-fma COMMAND ${GSR_NO_FMA} $<TARGET_FILE:${name}>)
    set_tests_properties(${name}.no-fma PROPERTIES SKIP_RETURN_CODE 77 LABELS unit)
  endif()
endfunction()

# Labels the tests of the calling folder by what they run (ctest -L LABEL; the doctest
# cases carry "unit" already): golden (a study against the goldens), pipeline (stages and
# the DAG as a user runs them), docs, fuzz. Called at the end of every folder that adds
# tests with add_test.
function(gsr_label_tests)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(t IN LISTS tests)
    if(t MATCHES "^golden[.]")
      set(label golden)
    elseif(t MATCHES "^docs[.]")
      set(label docs)
    elseif(t MATCHES "^fuzz[.]")
      set(label fuzz)
    else()
      set(label pipeline)
    endif()
    set_property(TEST ${t} APPEND PROPERTY LABELS ${label})
  endforeach()
endfunction()

# The tests ARGN need a whole ci run: they copy the one the fixture fixture.ci-study makes
# (tests/cli/ci_study_fixture.sh) instead of each rerunning the study.
set(GSR_CI_STUDY ${CMAKE_BINARY_DIR}/test-fixtures/runs/ci)
function(gsr_uses_ci_study)
  foreach(t IN LISTS ARGN)
    set_property(TEST ${t} APPEND PROPERTY FIXTURES_REQUIRED ci_study)
    set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT GSR_CI_STUDY=${GSR_CI_STUDY})
  endforeach()
endfunction()

# One folder per library of lib/ (its unit and physics tests), and cli/ (the stages and
# the pipeline as a user runs them), slurm/ (the cluster path).
add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(artifact)
add_subdirectory(stage)
add_subdirectory(pipeline)
add_subdirectory(analysis)
add_subdirectory(dem)
add_subdirectory(formats)
add_subdirectory(prep)
add_subdirectory(equilibrium)
add_subdirectory(response)
add_subdirectory(report)
add_subdirectory(crosscheck)
add_subdirectory(cli)
add_subdirectory(fuzz)

# The pipeline on a local one-node SLURM cluster (make test-slurm; root, which CI is):
# the ci study with every stage a job against golden/ci, and a cancelled job. Skipped
# (77) where the cluster cannot be started.
add_test(NAME slurm.ci-study COMMAND ${CMAKE_SOURCE_DIR}/tests/slurm/test_slurm.sh ${CMAKE_BINARY_DIR})
set_tests_properties(slurm.ci-study PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)

# The docs against the code and the runs: the dataset names read in one module, the
# dependency rules, the result numbers against the generated reports the goldens pin.
add_test(NAME docs.readers-in-one-module COMMAND ${CMAKE_SOURCE_DIR}/tests/docs/readers_in_one_module.sh ${CMAKE_SOURCE_DIR})
add_test(NAME docs.dependency-rules COMMAND ${CMAKE_SOURCE_DIR}/tests/docs/dependency_rules.sh ${CMAKE_SOURCE_DIR})
add_test(NAME docs.numbers-from-runs COMMAND ${CMAKE_SOURCE_DIR}/tests/docs/numbers_from_runs.sh ${CMAKE_SOURCE_DIR})
gsr_label_tests()
