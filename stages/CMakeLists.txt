# One executable per stage; each main only wires the scaffold to lib/.
function(gsr_add_stage name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE gsr_stage ${ARGN})
endfunction()

gsr_add_stage(plan plan.cpp gsr_pipeline)
gsr_add_stage(artifact-check artifact-check.cpp gsr_artifact)
gsr_add_stage(prepare prepare.cpp gsr_prep gsr_artifact)
gsr_add_stage(equilibrate equilibrate.cpp gsr_equilibrium)
gsr_add_stage(packing-summary packing-summary.cpp gsr_report)
