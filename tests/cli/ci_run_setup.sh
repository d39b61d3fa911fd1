# Shared set-up of the tests that need a whole ci run (sourced): a temporary folder and a
# fresh `make study WORKFLOW=ci` (the report and the load-angle sweep) into it, with the binaries of BUILD_DIR:
# a copy (times kept) of the CTest fixture's run when GSR_CI_STUDY names one
# (ci_study_fixture.sh), else a run of its own.
#   source ci_run_setup.sh SOURCE_DIR BUILD_DIR   -> $src, $build, $dir (removed on exit),
#                                                    $run = $dir/runs/ci; the shell is in $src
src=$1 build=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$src" || exit 1
if [ -n "${GSR_CI_STUDY-}" ] && [ -f "$GSR_CI_STUDY/report.md" ]; then
  mkdir -p "$dir/runs" && cp -a "$GSR_CI_STUDY" "$dir/runs/ci" || { echo "FAIL: cannot copy $GSR_CI_STUDY"; exit 1; }
else
  "$src/tests/cli/ci_study_fixture.sh" "$src" "$build" "$dir" || exit 1
fi
run=$dir/runs/ci
