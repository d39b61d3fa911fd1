# Tables and figure data over the artifacts of a workflow.
add_library(gsr_report STATIC packing_table.cpp study_report.cpp gg_rl_claim.cpp report_html.cpp angle_table.cpp angle_sweep.cpp export_csv.cpp
            stiffness_table.cpp graded_table.cpp profile_table.cpp response_table.cpp
            periodic_cell_table.cpp)
target_include_directories(gsr_report PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_link_libraries(gsr_report PUBLIC gsr_formats gsr_dem gsr_artifact gsr_core)
