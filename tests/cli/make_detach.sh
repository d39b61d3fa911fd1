#!/usr/bin/env bash
# make detach: the goal runs as a make detached from the terminal (setsid), so the shell that
# started it may go; it makes what the attended goal makes (figure9.svg with the golden
# bytes of the ci workflow), and its log, named in the message, ends with the headline.
# usage: make_detach.sh SOURCE_DIR BUILD_DIR
set -u
src=$1 build=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$src" || exit 1
out=$(make -f Makefile.pipeline --no-print-directory detach GOAL=figure9 WORKFLOW=ci RUNS="$dir/runs" BUILD="$build" SKIP_BUILD=1) ||
  { echo "FAIL: make detach: exit $?"; echo "$out"; exit 1; }
echo "$out"
pid=$(sed -n 's/.* runs as process \([0-9]*\), detached from this terminal.*/\1/p' <<<"$out")
log=$(sed -n 's/.*; its output: \(.*\)$/\1/p' <<<"$out")
[ -n "$pid" ] && [ -n "$log" ] || { echo "FAIL: the message names no process or log"; exit 1; }
sid=$(ps -o sid= -p "$pid" | tr -d ' ')
[ -z "$sid" ] || [ "$sid" = "$pid" ] || { echo "FAIL: the make is not detached from the terminal (sid $sid, pid $pid)"; exit 1; }
for _ in $(seq 600); do kill -0 "$pid" 2>/dev/null || break; sleep 0.5; done
kill -0 "$pid" 2>/dev/null && { echo "FAIL: the detached make still runs after 300 s"; kill -- -"$pid"; exit 1; }
grep -q "^figure9: .* stage commands run" "$log" && grep -q "^So the paper's 10 %" "$log" ||
  { echo "FAIL: the log does not end as figure9 does"; tail -5 "$log"; exit 1; }
want=$(awk '$2 == "./figure9.svg" {print $1}' golden/ci/FILES_SHA256)
got=$(sha256sum "$dir/runs/ci/figure9.svg" | awk '{print $1}')
[ "$got" = "$want" ] || { echo "FAIL: figure9.svg is not the golden bytes"; exit 1; }
out=$(make -f Makefile.pipeline --no-print-directory detach WORKFLOW=ci RUNS="$dir/runs" 2>&1) && { echo "FAIL: no GOAL accepted"; exit 1; }
grep -q "GOAL= is empty" <<<"$out" || { echo "FAIL: no GOAL: $out"; exit 1; }
echo ok
