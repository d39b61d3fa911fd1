# One executable per stage; each main only wires the scaffold to lib/.
# stage_programs: all of them as one target, which `make build` asks for: an up-to-date
# tree is then checked in one pass (naming the 15 programs to cmake --build walks their
# libraries once per program, about 8 s on 2 cores with nothing to do).
add_custom_target(stage_programs)
function(gsr_add_stage name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE gsr_stage ${ARGN})
  add_dependencies(stage_programs ${name})
endfunction()

gsr_add_stage(plan plan.cpp gsr_pipeline gsr_prep)
gsr_add_stage(artifact-check artifact-check.cpp gsr_schemas)
gsr_add_stage(prepare prepare.cpp gsr_prep gsr_formats)
gsr_add_stage(equilibrate equilibrate.cpp gsr_equilibrium gsr_response gsr_formats)
gsr_add_stage(packing-summary packing-summary.cpp gsr_report)
gsr_add_stage(overload overload.cpp gsr_response gsr_formats)
gsr_add_stage(response-summary response-summary.cpp gsr_report gsr_formats)
gsr_add_stage(coarse-grain coarse-grain.cpp gsr_formats)
gsr_add_stage(profile-table profile-table.cpp gsr_report gsr_formats)
gsr_add_stage(elastic-fit elastic-fit.cpp gsr_formats)
gsr_add_stage(report report.cpp gsr_report)
gsr_add_stage(angle-table angle-table.cpp gsr_report gsr_formats)
gsr_add_stage(network-stiffness network-stiffness.cpp gsr_formats)
gsr_add_stage(stiffness-table stiffness-table.cpp gsr_report gsr_formats)
gsr_add_stage(periodic-cell periodic-cell.cpp gsr_report gsr_formats)
gsr_add_stage(export export.cpp gsr_report gsr_formats)
