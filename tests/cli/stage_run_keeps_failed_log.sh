#!/usr/bin/env bash
# A rerun keeps the failed run's log: scripts/stage-run.sh on a command that fails, then on
# one that succeeds for the same target: the failed run's log is kept beside the new one
# (with its exit code), the new log ends with exit 0, and a third, successful run keeps
# nothing more.
# usage: stage_run_keeps_failed_log.sh SOURCE_DIR
set -u
src=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
run=$dir/runs/x
stage() { "$src/scripts/stage-run.sh" "$run" bash -c "$1" fake-bin --out "$run/a/target.h5"; }
stage 'echo "first run: broken input" >&2; exit 2' 2> "$dir/err1" && { echo "FAIL: the failing command passed"; exit 1; }
grep -q "FAILED (exit 2)" "$dir/err1" || { echo "FAIL: no FAILED line"; cat "$dir/err1"; exit 1; }
stage 'echo "second run: fine" >&2' 2> "$dir/err2" || { echo "FAIL: the second run failed"; cat "$dir/err2"; exit 1; }
log=$run/logs/a/target.h5.log failed=$run/logs/a/target.h5.failed.log
grep -q "first run: broken input" "$failed" && tail -n 1 "$failed" | grep -q ": exit 2 after " ||
  { echo "FAIL: the failed run's log is not kept as $failed"; exit 1; }
grep -q "second run: fine" "$log" && tail -n 1 "$log" | grep -q ": exit 0 after " || { echo "FAIL: the new log"; exit 1; }
grep -q "is kept as $failed" "$dir/err2" || { echo "FAIL: the rerun does not say where the failed log went"; exit 1; }
stage 'echo "third run" >&2' 2> "$dir/err3" || exit 1
grep -q "first run" "$failed" && ! grep -q "kept as" "$dir/err3" || { echo "FAIL: a successful run's log was moved"; exit 1; }
echo ok
