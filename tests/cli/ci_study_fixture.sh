#!/usr/bin/env bash
# The CTest fixture fixture.ci-study: one fresh `make study WORKFLOW=ci` into FOLDER/runs/ci
# with the binaries of BUILD_DIR, which the tests that need a whole ci run copy
# (ci_run_setup.sh, through GSR_CI_STUDY) instead of each rerunning the study; without the
# fixture, ci_run_setup.sh runs this script into its own folder.
# usage: ci_study_fixture.sh SOURCE_DIR BUILD_DIR FOLDER
set -euo pipefail
src=$1 build=$2 folder=$3
rm -rf "$folder"
mkdir -p "$folder"
cd "$src"
make -f Makefile.pipeline --no-print-directory WORKFLOW=ci SKIP_BUILD=1 BUILD="$build" RUNS="$folder/runs" study -j2 \
  > "$folder/make.log" 2>&1 || { cat "$folder/make.log"; echo "FAIL: the ci run failed"; exit 1; }
echo "ci study in $folder/runs/ci"
