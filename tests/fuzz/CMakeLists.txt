# Fuzzers of the readers: every artifact kind (fuzz_artifact.cpp, one executable per kind),
# workflow files and stage parameter files (fuzz_yaml.cpp). With GSR_FUZZ (clang) they are
# libFuzzer targets, instrumented for coverage and built with AddressSanitizer and
# UndefinedBehaviorSanitizer (make fuzz, make fuzz-short). In every build each is also a
# replay executable (replay_main.cpp) that the test suite runs on the committed corpus and
# the inputs of every finding (tests/fuzz/corpus/<target>/).
add_library(gsr_fuzz_edits STATIC edit_program.cpp)
target_include_directories(gsr_fuzz_edits PUBLIC ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(gsr_fuzz_edits PUBLIC gsr_test_support)

set(GSR_FUZZ_TARGETS "")
function(gsr_add_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS;DEFINITIONS" ${ARGN})
  if(GSR_FUZZ)
    add_executable(${name} ${F_SOURCES})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${name} ${F_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
  endif()
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE ${F_DEFINITIONS})
  set(GSR_FUZZ_TARGETS ${GSR_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

foreach(kind deposit packing response profile fit)
  gsr_add_fuzz_target(fuzz_${kind} SOURCES fuzz_artifact.cpp LIBS gsr_fuzz_edits gsr_formats
                      DEFINITIONS GSR_FUZZ_FORMAT="gsr.${kind}")
endforeach()
gsr_add_fuzz_target(fuzz_workflow SOURCES fuzz_yaml.cpp LIBS gsr_pipeline gsr_core DEFINITIONS GSR_FUZZ_YAML_WORKFLOW)
gsr_add_fuzz_target(fuzz_stage_params SOURCES fuzz_yaml.cpp LIBS gsr_core)
add_custom_target(fuzz_targets DEPENDS ${GSR_FUZZ_TARGETS})

# The committed corpus and every finding's input, replayed (bases from a fresh ci run).
if(NOT GSR_FUZZ)
  add_test(NAME fuzz.replay-corpus
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzers.sh replay ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(fuzz.replay-corpus PROPERTIES TIMEOUT 600)
  gsr_uses_ci_study(fuzz.replay-corpus)
endif()
gsr_label_tests()
