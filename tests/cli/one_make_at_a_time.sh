#!/usr/bin/env bash
# Two makes on the same run folder: the second stops at once with a clear message (exit
# 2), the first finishes, and its run is the golden one. Several goals in one make -j2
# share its lock: they all get made.
# usage: one_make_at_a_time.sh SOURCE_DIR BUILD_DIR
set -u
src=$1 build=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$src"
mk() { make -f Makefile.pipeline --no-print-directory WORKFLOW=ci SKIP_BUILD=1 BUILD="$build" RUNS="$dir" "$@"; }
mk plan > /dev/null 2>&1 || { echo "FAIL: plan"; exit 1; }
mk study > "$dir/first.log" 2>&1 &
first=$!
for _ in $(seq 100); do [ -s "$dir/first.log" ] && break; sleep 0.05; done
sleep 0.5
mk study > "$dir/second.log" 2>&1
rc=$?
wait $first || { cat "$dir/first.log"; echo "FAIL: the first make failed"; exit 1; }
[ $rc -ne 0 ] || { cat "$dir/second.log"; echo "FAIL: the second make ran beside the first"; exit 1; }
grep -q "another make is running on this run folder" "$dir/second.log" || { cat "$dir/second.log"; echo "FAIL: no clear message"; exit 1; }
scripts/check-golden.sh "$dir/ci" golden/ci "$build/bin/artifact-check" || { echo "FAIL: the first make's run is not the golden one"; exit 1; }
rm -f "$dir/ci/figure9.svg" "$dir/ci/figure10.svg"
mk -j2 figure9 figure10 > "$dir/both.log" 2>&1 || { cat "$dir/both.log"; echo "FAIL: make -j2 figure9 figure10"; exit 1; }
[ -f "$dir/ci/figure9.svg" ] && [ -f "$dir/ci/figure10.svg" ] || { cat "$dir/both.log"; echo "FAIL: a goal was not made"; exit 1; }
echo ok
