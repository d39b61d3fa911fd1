# Command-line behaviour of the executables: exit codes (0 / 2 bad input / 1 internal)
# and messages that name the file, key and value.
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(BAD ${CMAKE_SOURCE_DIR}/tests/data/workflows)

function(gsr_cli_test name code pattern)
  add_test(NAME cli.${name} COMMAND ${EXPECT} ${code} ${pattern} -- ${ARGN})
endfunction()
# plan refuses a workflow file (exit 2, the message matching pattern), writing nothing.
function(gsr_plan_refuses name pattern params)
  gsr_cli_test(plan.${name} 2 ${pattern} $<TARGET_FILE:plan> --params ${params} --out ${CMAKE_CURRENT_BINARY_DIR}/bad-run)
endfunction()

gsr_plan_refuses(unknown-key "unknown-key.yaml:4: contact.mu_typo: unknown key.*did you mean 'mu'" ${BAD}/unknown-key.yaml)
gsr_plan_refuses(unknown-normal-law "unknown-normal-law.yaml: contact.normal_law: unknown normal law.*hookean.*one of linear" ${BAD}/unknown-normal-law.yaml)
gsr_plan_refuses(unknown-tangential-law "unknown-tangential-law.yaml: contact.tangential_law: unknown tangential law.*hookean.*one of linear" ${BAD}/unknown-tangential-law.yaml)
gsr_plan_refuses(negative-count "negative-count.yaml:3: grains.count: value out of range \\(got -3600" ${BAD}/negative-count.yaml)
gsr_plan_refuses(negative-tolerance "equilibrium.weight_tolerance: value out of range" ${BAD}/negative-tolerance.yaml)
gsr_plan_refuses(malformed-yaml "malformed.yaml:[0-9]+:[0-9]+: malformed YAML" ${BAD}/malformed.yaml)
gsr_plan_refuses(missing-file "no-such-file.yaml: cannot open file" ${BAD}/no-such-file.yaml)
gsr_plan_refuses(unsafe-name "name: value not allowed" ${BAD}/unsafe-name.yaml)
gsr_cli_test(plan.missing-params 2 "--params: missing option"
             $<TARGET_FILE:plan> --out ${CMAKE_CURRENT_BINARY_DIR}/bad-run)
gsr_cli_test(plan.unknown-option 2 "unrecognised option '--bogus'" $<TARGET_FILE:plan> --bogus)
gsr_cli_test(plan.version 0 "^plan [^ ]+$" $<TARGET_FILE:plan> --version)
# prepare has a required option (--sample): --version and --help still answer alone.
gsr_cli_test(prepare.version 0 "^prepare [^ ]+$" $<TARGET_FILE:prepare> --version)
gsr_cli_test(prepare.help 0 "--sample arg +sample number" $<TARGET_FILE:prepare> --help)
gsr_cli_test(plan.help 0 "Exit codes: 0 success, 2 bad input, 1 internal failure" $<TARGET_FILE:plan> --help)
gsr_cli_test(artifact-check.not-hdf5 2 "unknown-key.yaml: not an HDF5 file"
             $<TARGET_FILE:artifact-check> --in ${BAD}/unknown-key.yaml)
foreach(w ci quick paper paper-exact ensemble-900)
  gsr_cli_test(plan.workflow-${w} 0 "wrote .*params/prepare-rain-like.yaml|[0-9]+ files unchanged"
               $<TARGET_FILE:plan> --log-level debug --params ${CMAKE_SOURCE_DIR}/workflows/${w}.yaml
               --out ${CMAKE_CURRENT_BINARY_DIR}/plan-${w})
endforeach()

add_executable(write_test_artifact write_test_artifact.cpp)
target_link_libraries(write_test_artifact PRIVATE gsr_artifact)
add_test(NAME cli.artifact-check.corrupted-dataset
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corrupt_artifact.sh $<TARGET_FILE:write_test_artifact>
                 $<TARGET_FILE:artifact-check>)
add_test(NAME cli.plan.rewrites-only-changes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plan_rewrites_only_changes.sh $<TARGET_FILE:plan>
                 ${CMAKE_SOURCE_DIR}/workflows/ci.yaml)

# prepare / equilibrate (the ci workflow's physics, first samples).
add_test(NAME cli.stages.reproducible
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stages_reproducible.sh ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_SOURCE_DIR}/workflows/ci.yaml)
add_test(NAME cli.equilibrate.bad-input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/equilibrate_bad_input.sh ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_SOURCE_DIR}/workflows/ci.yaml)
add_test(NAME cli.overload.bad-input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/overload_bad_input.sh ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_SOURCE_DIR}/workflows/ci.yaml)
add_test(NAME cli.coarse-grain.bad-input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/coarse_grain_bad_input.sh ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_SOURCE_DIR}/workflows/ci.yaml)
add_test(NAME cli.overload.dynamic-audit
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/overload_dynamic_audit.sh ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_SOURCE_DIR}/workflows/ci.yaml)
add_test(NAME cli.overload.threads-identical
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/overload_threads.sh ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_SOURCE_DIR}/workflows/ci.yaml)
gsr_cli_test(plan.grid-wider-than-box 0 "prepare-rain-like.yaml|[0-9]+ files unchanged"
             $<TARGET_FILE:plan> --log-level debug --params ${BAD}/grid-wider-than-box.yaml
             --out ${CMAKE_CURRENT_BINARY_DIR}/narrow-run)
# A grid whose pitch exceeds the width cannot hold the grains.
gsr_cli_test(prepare.grid-wider-than-box 2 "box too narrow for the grid of grains"
             $<TARGET_FILE:prepare> --params ${CMAKE_CURRENT_BINARY_DIR}/narrow-run/params/prepare-rain-like.yaml
             --sample 1 --out ${CMAKE_CURRENT_BINARY_DIR}/narrow-run/deposit.h5)
set_tests_properties(cli.prepare.grid-wider-than-box PROPERTIES DEPENDS cli.plan.grid-wider-than-box)
gsr_cli_test(prepare.missing-sample 2 "--sample.*required"
             $<TARGET_FILE:prepare> --params ${CMAKE_SOURCE_DIR}/workflows/ci.yaml --out x.h5)
add_test(NAME cli.pipeline.jobs-reproducible
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pipeline_jobs_reproducible.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(cli.pipeline.jobs-reproducible PROPERTIES TIMEOUT 300)
# A box too narrow for the grains themselves (N = 1: W < 2 (2 R_max + skin)).
gsr_cli_test(plan.box-too-narrow 0 "prepare-rain-like.yaml|[0-9]+ files unchanged"
             $<TARGET_FILE:plan> --log-level debug --params ${BAD}/box-too-narrow.yaml
             --out ${CMAKE_CURRENT_BINARY_DIR}/tiny-run)
gsr_cli_test(prepare.box-too-narrow 2 "width: periodic width too small for the largest discs"
             $<TARGET_FILE:prepare> --params ${CMAKE_CURRENT_BINARY_DIR}/tiny-run/params/prepare-rain-like.yaml
             --sample 1 --out ${CMAKE_CURRENT_BINARY_DIR}/tiny-run/deposit.h5)
set_tests_properties(cli.prepare.box-too-narrow PROPERTIES DEPENDS cli.plan.box-too-narrow)

# The golden regression of the ci workflow: rerun from scratch, every artifact's contents
# and every other file's bytes against golden/ci -- and again with glibc's non-FMA code paths.
add_test(NAME golden.ci
         COMMAND make -f Makefile.pipeline --no-print-directory check-golden WORKFLOW=ci SKIP_BUILD=1
                 BUILD=${CMAKE_BINARY_DIR} -j2
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME golden.ci.no-fma
         COMMAND ${GSR_NO_FMA} make -f Makefile.pipeline --no-print-directory check-golden WORKFLOW=ci SKIP_BUILD=1
                 BUILD=${CMAKE_BINARY_DIR} -j2
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(golden.ci.no-fma PROPERTIES SKIP_RETURN_CODE 77)
# Once more in an environment unlike the blessing one: another locale, time zone, freshly
# allocated memory filled with a pattern, thread-count variables of OpenMP and Eigen, and
# the integrator's SSE2 loops (golden.ci runs the widest this CPU has).
add_test(NAME golden.ci.environment
         COMMAND env LANG=C.UTF-8 LC_ALL=C.UTF-8 TZ=Pacific/Chatham MALLOC_PERTURB_=165 OMP_NUM_THREADS=3
                 EIGEN_NUM_THREADS=3 GSR_VECTOR_WIDTH=baseline make -f Makefile.pipeline --no-print-directory check-golden WORKFLOW=ci
                 SKIP_BUILD=1 BUILD=${CMAKE_BINARY_DIR} -j1
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# The fast model (quick: the paper workflow at N = 900, static-sliding responses, the dynamic audit) is
# pinned as well, at N = 900.
add_test(NAME golden.quick
         COMMAND make -f Makefile.pipeline --no-print-directory check-golden WORKFLOW=quick SKIP_BUILD=1
                 BUILD=${CMAKE_BINARY_DIR} -j2
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(golden.ci golden.ci.no-fma golden.ci.environment golden.quick PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
# Mistakes of a make command line name their fix: a misspelt workflow or what-changed
# target, make run from another folder, no executables to run.
add_test(NAME cli.make.misspelt-workflow
         COMMAND ${EXPECT} 2 "did you mean WORKFLOW=quick[?]" --
                 make -f Makefile.pipeline --no-print-directory plan WORKFLOW=quik SKIP_BUILD=1 BUILD=${CMAKE_BINARY_DIR}
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME cli.make.misspelt-target
         COMMAND ${EXPECT} 2 "'figur9' is not a goal with stages; did you mean TARGET=figure9[?]" --
                 make -f Makefile.pipeline --no-print-directory what-changed WORKFLOW=ci TARGET=figur9 SKIP_BUILD=1
                 BUILD=${CMAKE_BINARY_DIR}
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME cli.make.other-folder
         COMMAND ${EXPECT} 2 "run make in the project folder: make -C ${CMAKE_SOURCE_DIR} -f Makefile.pipeline plan" --
                 make -f ${CMAKE_SOURCE_DIR}/Makefile.pipeline --no-print-directory plan
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME cli.make.no-executables
         COMMAND ${EXPECT} 2 "build them with 'make -f Makefile.pipeline build'" --
                 make -f Makefile.pipeline --no-print-directory plan WORKFLOW=ci SKIP_BUILD=1
                 BUILD=${CMAKE_CURRENT_BINARY_DIR}/no-such-build
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# make clean asks before it removes a run folder (CONFIRM=1 without a terminal).
add_test(NAME cli.make.clean-asks
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make_clean_asks.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
# make help: the targets of Makefile.pipeline, each cost quoted from the file it cites.
add_test(NAME cli.make.help COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make_help.sh ${CMAKE_SOURCE_DIR})
# make status: done, stale and missing per stage kind as make sees them; runs nothing.
add_test(NAME cli.make.status COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make_status.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME cli.make.window-series COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/window_series.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
# SAMPLES=, PREPARATIONS=, DIRECTIONS=, SET= through the plan: what make reruns, and back.
add_test(NAME cli.make.subsets-overrides
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make_subsets_overrides.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
# A missing golden list fails the check.
add_test(NAME golden.missing-list-fails
         COMMAND ${EXPECT} 2 "no golden/none/CONTENT_SHA256" --
                 make -f Makefile.pipeline --no-print-directory check-golden WORKFLOW=none SKIP_BUILD=1
                 BUILD=${CMAKE_BINARY_DIR}
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME golden.detects-changes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden_detects_changes.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(golden.detects-changes PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
add_test(NAME cli.pipeline.reruns-what-changed
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make_reruns_what_changed.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(cli.pipeline.reruns-what-changed PROPERTIES TIMEOUT 300)
add_test(NAME cli.pipeline.sigkill-leaves-nothing
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sigkill_leaves_nothing.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})

# Hostile command lines and YAML: refused before any work, with the option or key named.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/dup-key.yaml "name: a\ngrains:\n  count: 10\ngrains:\n  count: 20\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/two-docs.yaml "name: a\n---\nname: b\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/empty.yaml "")
gsr_plan_refuses(duplicate-key "dup-key.yaml:4: grains: duplicate key" ${CMAKE_CURRENT_BINARY_DIR}/dup-key.yaml)
gsr_plan_refuses(two-documents "two-docs.yaml:3: more than one YAML document" ${CMAKE_CURRENT_BINARY_DIR}/two-docs.yaml)
gsr_plan_refuses(empty-file "empty.yaml: empty YAML file" ${CMAKE_CURRENT_BINARY_DIR}/empty.yaml)
gsr_plan_refuses(directory "a directory, not a file" ${CMAKE_CURRENT_BINARY_DIR})
gsr_cli_test(plan.stray-argument 2 "unexpected argument 'stray'"
             $<TARGET_FILE:plan> --params ${CMAKE_SOURCE_DIR}/workflows/ci.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/bad-run stray)
# (through sh: CTest drops an empty argument)
gsr_cli_test(artifact-check.empty-out 2 "--out: empty output name"
             sh -c [["$0" --in "$1" --out '']] $<TARGET_FILE:artifact-check> ${BAD}/unknown-key.yaml)
string(REPEAT "a" 252 GSR_LONG_NAME)
gsr_cli_test(artifact-check.out-name-too-long 2 "--out: output name too long"
             $<TARGET_FILE:artifact-check> --in ${BAD}/unknown-key.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/${GSR_LONG_NAME})
gsr_cli_test(artifact-check.out-is-input 2 "--out: the output would overwrite a file the stage reads"
             $<TARGET_FILE:artifact-check> --in ${BAD}/unknown-key.yaml --out ${BAD}/unknown-key.yaml)
add_test(NAME cli.pipeline.one-make-at-a-time
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/one_make_at_a_time.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(cli.pipeline.one-make-at-a-time PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
# Byte flips in every kind of artifact, read after a good one: refused (exit 2) or
# harmless (every checksum still holds), never a crash.
add_test(NAME cli.artifact.flip-sweep
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/flip_sweep.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR} 60)
set_tests_properties(cli.artifact.flip-sweep PROPERTIES TIMEOUT 600)
# Artifacts whose values were edited and checksums recomputed: refused by their consumers.
add_executable(reseal_artifact reseal_artifact.cpp)
target_link_libraries(reseal_artifact PRIVATE gsr_test_support)
add_test(NAME cli.artifact.resealed-values
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resealed_artifacts.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                 $<TARGET_FILE:reseal_artifact>)
set_tests_properties(cli.artifact.resealed-values PROPERTIES TIMEOUT 300)
# Every edit of every dataset and attribute of every kind (values and shapes), resealed,
# through every consumer in the DAG: refused naming the file and the dataset, or harmless.
# Every 12th dataset and attribute here (the readers' fuzzers make the same edits in
# process, far faster: docs/fuzzing.md); `make -f Makefile.pipeline schema-sweep` runs all.
add_test(NAME cli.artifact.schema-sweep
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/schema_sweep.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                 $<TARGET_FILE:reseal_artifact> 12)
set_tests_properties(cli.artifact.schema-sweep PROPERTIES TIMEOUT 1800)
# Outputs that would overwrite an input, a parameter file or a non-regular file: refused.
add_test(NAME cli.stage.outputs-never-inputs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/outputs_never_inputs.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(cli.stage.outputs-never-inputs PROPERTIES TIMEOUT 300)
# The whole ci study with every stage under strace: nothing written outside its outputs.
# Any list of load directions runs end to end (three, one negative, no 45 degrees).
add_test(NAME cli.pipeline.any-directions
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/any_directions.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(cli.pipeline.any-directions PROPERTIES TIMEOUT 600)
add_test(NAME cli.pipeline.writes-only-outputs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/writes_only_out.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(cli.pipeline.writes-only-outputs PROPERTIES TIMEOUT 600)
# A full disk: every kind of output fails cleanly (root only: it mounts a tmpfs).
add_test(NAME cli.pipeline.disk-full
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/disk_full.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(cli.pipeline.disk-full PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
# export's CSV read by the Python example of docs/export.md.
add_test(NAME cli.export.python-example
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/export_python.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME cli.make.detach COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make_detach.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME cli.stage-run.keeps-failed-log
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stage_run_keeps_failed_log.sh ${CMAKE_SOURCE_DIR})
add_test(NAME cli.read-artifacts.h5py-example
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/read_artifacts_python.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
gsr_uses_ci_study(cli.read-artifacts.h5py-example)
add_test(NAME cli.report.bad-input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_bad_input.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(cli.report.bad-input PROPERTIES TIMEOUT 300)

# The sweep's stages refuse inputs that do not fit together.
add_test(NAME cli.sweep.bad-input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_bad_input.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(cli.sweep.bad-input PROPERTIES TIMEOUT 300)

# elastic-fit --predict: the orthotropic model with isotropic constants (C11 = C33 = 3,
# C13 = C55 = 1: lambda = mu, nu = 0.25) prints the isotropic profile's numbers; bad
# constants, a missing constant, a period of 0 and |theta| > 90 are refused with exit 2.
gsr_cli_test(elastic-fit.predict-orthotropic 0 "0.5,0.554645840742811"
             $<TARGET_FILE:elastic-fit> --predict --model orthotropic --c11 3 --c13 1 --c33 3 --c55 1
             --theta 30 --h 1 --window 0.4 --period 4.3 --x 0 0.5)
gsr_cli_test(elastic-fit.predict-isotropic 0 "0.5,0.554645840742811"
             $<TARGET_FILE:elastic-fit> --predict --nu 0.25 --theta 30 --h 1 --window 0.4 --period 4.3 --x 0 0.5)
gsr_cli_test(elastic-fit.predict-not-positive-definite 2
             "--c11 --c13 --c33 --c55: elastic constants not positive definite \\(got 1 2 1 1, expected C11 > 0"
             $<TARGET_FILE:elastic-fit> --predict --model orthotropic --c11 1 --c13 2 --c33 1 --c55 1 --period 4)
gsr_cli_test(elastic-fit.predict-missing-constant 2 "--c13: missing option"
             $<TARGET_FILE:elastic-fit> --predict --model orthotropic --c11 1 --period 4)
gsr_cli_test(elastic-fit.predict-orthotropic-period 2 "--period: the orthotropic layer is periodic"
             $<TARGET_FILE:elastic-fit> --predict --model orthotropic --c11 1 --c13 0 --c33 1 --c55 1)
gsr_cli_test(elastic-fit.predict-theta-range 2 "--theta: load angle out of range \\(got 95"
             $<TARGET_FILE:elastic-fit> --predict --theta 95)
gsr_cli_test(elastic-fit.predict-unknown-model 2 "--model: unknown elastic model \\(got cubic"
             $<TARGET_FILE:elastic-fit> --predict --model cubic)
# The fast model's held deposition at its own step: the same bits with the baseline loops
# and glibc's non-FMA libm paths.
add_test(NAME cli.prepare.fast-deposition-reproducible
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fast_deposition_reproducible.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(cli.prepare.fast-deposition-reproducible PROPERTIES TIMEOUT 300)
add_test(NAME cli.checkpoint-resume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint_resume.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                 $<TARGET_FILE:reseal_artifact>)
set_tests_properties(cli.checkpoint-resume PROPERTIES TIMEOUT 120)
add_test(NAME cli.pipeline.one-preparation
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/one_preparation.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(cli.pipeline.one-preparation PROPERTIES TIMEOUT 600)

# The tests of bad input, short enough to run under the sanitizers in CI
# (make -f Makefile.pipeline sanitize-fast: these and the unit tests).
set_tests_properties(cli.artifact-check.corrupted-dataset cli.equilibrate.bad-input cli.overload.bad-input
                     cli.coarse-grain.bad-input cli.report.bad-input cli.sweep.bad-input
                     cli.artifact.resealed-values cli.stage.outputs-never-inputs
                     PROPERTIES LABELS input)
# The ci study the tests below copy (gsr_uses_ci_study).
add_test(NAME fixture.ci-study
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ci_study_fixture.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                 ${CMAKE_BINARY_DIR}/test-fixtures)
set_tests_properties(fixture.ci-study PROPERTIES FIXTURES_SETUP ci_study TIMEOUT 300)
gsr_uses_ci_study(golden.detects-changes cli.make.status cli.make.window-series cli.make.subsets-overrides cli.artifact.flip-sweep cli.artifact.resealed-values cli.artifact.schema-sweep
                  cli.stage.outputs-never-inputs cli.pipeline.disk-full cli.report.bad-input cli.sweep.bad-input)
gsr_label_tests()
add_test(NAME cli.stage-run.eta COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stage_run_eta.sh ${CMAKE_SOURCE_DIR})
