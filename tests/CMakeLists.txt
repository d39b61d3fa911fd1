# Unit and physics tests (doctest, one executable per concern, each test case registered
# with CTest) and command-line tests (exit codes and messages of the executables).
set(GSR_NO_FMA_ENV "GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA")

# gsr_add_doctest(NAME SOURCES a.cpp b.cpp LIBS gsr_core ... [NO_FMA_TOO])
# NO_FMA_TOO registers the whole binary once more under the GLIBC_TUNABLES setting that
# makes glibc's libm take its non-FMA code paths: results must not change bits.
function(gsr_add_doctest name)
  cmake_parse_arguments(T "NO_FMA_TOO" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES} ${CMAKE_SOURCE_DIR}/tests/doctest_main.cpp)
  target_link_libraries(${name} PRIVATE ${T_LIBS} doctest::doctest)
  target_compile_definitions(${name} PRIVATE GSR_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
                                             GSR_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  doctest_discover_tests(${name})
  if(T_NO_FMA_TOO)
    add_test(NAME ${name}.no-fma COMMAND ${name})
    set_tests_properties(${name}.no-fma PROPERTIES ENVIRONMENT "${GSR_NO_FMA_ENV}")
  endif()
endfunction()

add_subdirectory(unit)
add_subdirectory(cli)
add_subdirectory(analysis)
add_subdirectory(dem)
add_subdirectory(prep)
add_subdirectory(response)
add_subdirectory(crosscheck)
