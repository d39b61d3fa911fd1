gsr_add_doctest(response_tests SOURCES test_static_network.cpp test_overload.cpp test_network_stiffness.cpp
                test_contact_law_cases_static.cpp test_static_finish.cpp test_periodic_cell.cpp test_frictional_cell.cpp
                LIBS gsr_response NO_FMA_TOO)
target_include_directories(response_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/dem)

# The static solve on an emulated machine (other cache sizes, glibc hwcaps, threads).
add_executable(emulate_machine emulate_machine.cpp)
target_link_libraries(emulate_machine PRIVATE gsr_response)
target_include_directories(emulate_machine PRIVATE ${CMAKE_SOURCE_DIR}/tests/dem)
add_test(NAME response.emulate-machine
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/emulate_machine.sh $<TARGET_FILE:emulate_machine>)
gsr_label_tests()
