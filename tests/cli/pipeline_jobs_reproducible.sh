#!/usr/bin/env bash
# The ci workflow (every stage, figures 6-11) through Makefile.pipeline: make -j1 and make -j2
# give identical bytes (artifacts, table, figure files), and a second make does nothing.
# usage: pipeline_jobs_reproducible.sh SOURCE_DIR BUILD_DIR
set -eu
src=$1 build=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$src"
mk() { make -f Makefile.pipeline --no-print-directory WORKFLOW=ci SKIP_BUILD=1 BUILD="$build" "$@"; }
# Two run folders at different places: artifacts record their inputs relative to
# themselves, so the bytes must not depend on where the folder is.
mk figures RUNS="$dir/a" -j1 > "$dir/a.log" 2>&1 || { cat "$dir/a.log"; exit 1; }
mk figures RUNS="$dir/elsewhere/b" -j2 > "$dir/b.log" 2>&1 || { cat "$dir/b.log"; exit 1; }
sums() { (cd "$1/ci" && find . -type f \( -name '*.h5' -o -name '*.md' -o -name '*.svg' -o -name '*.png' -o -name '*.dat' \) | sort | xargs sha256sum); }
a=$(sums "$dir/a") b=$(sums "$dir/elsewhere/b")
echo "$a"
[ "$(echo "$a" | grep -c 'packing.h5')" = 4 ] || { echo "FAIL: expected 4 packings"; exit 1; }
[ "$a" = "$b" ] || { echo "FAIL: -j1 and -j2 differ"; diff <(echo "$a") <(echo "$b"); exit 1; }
mk figures RUNS="$dir/a" -n 2>&1 | grep -E "bin/(prepare|equilibrate|overload|coarse-grain|elastic-fit|packing-summary|profile-table)" && { echo "FAIL: second make would rerun stages"; exit 1; }
echo ok
