#!/usr/bin/env bash
# make status counts per stage kind the targets done, stale and missing as make sees them
# (a touched packing, a removed deposit, a workflow edit), lists the results, estimates the
# cost from the logs, and runs nothing; without a run it names the command that makes one.
# usage: make_status.sh SOURCE_DIR BUILD_DIR
set -u
source "$(dirname "$0")/ci_run_setup.sh" "$1" "$2"
fail() { echo "FAIL: $*"; exit 1; }
mk() { make -f Makefile.pipeline --no-print-directory WORKFLOW=ci SKIP_BUILD=1 BUILD="$build" "$@"; }
status() { out=$(mk RUNS="$dir/runs" status "$@" 2>&1) || fail "make status: exit $?: $out"; echo "$out"; }
expect() {  # expect KIND DONE STALE MISSING
  grep -qE "^  $1 +$2 +$3 +$4$" <<<"$out" || fail "$1: expected done $2, stale $3, missing $4"
}
stamp() { find "$dir/runs" -printf '%p %s %T@\n' | LC_ALL=C sort | md5sum; }

out=$(mk RUNS="$dir/none" status 2>&1); code=$?
echo "$out"
[ "$code" = 0 ] || fail "no run: exit $code"
grep -qF "no run of workflow ci in $dir/none/ci yet; make one with: make -f Makefile.pipeline figure9 WORKFLOW=ci" <<<"$out" \
  || fail "no run: no command to make one"

before=$(stamp)
status
for k in deposits packings; do expect $k 4 0 0; done
expect responses 8 0 0; expect profiles 4 0 0; expect fits 2 0 0; expect figures 6 0 0; expect report 1 0 0
grep -qF "results: $run/report.md $run/figure9.svg $run/headline.txt" <<<"$out" || fail "the results"
grep -q "to make: nothing" <<<"$out" || fail "up to date: not said"
[ "$(stamp)" = "$before" ] || fail "make status changed the run folder"

# A workflow edit of the fit: both fits and what reads them, with the note.
sed 's/nu_max: 0.49/nu_max: 0.45/' workflows/ci.yaml > "$dir/edited.yaml"
status WORKFLOW_FILE="$dir/edited.yaml"
expect fits 0 2 0; expect profiles 4 0 0; expect report 0 1 0
grep -q "note: .*edited.yaml (as planned now) changes 2 parameter files" <<<"$out" || fail "no note of the workflow edit"

# A newer packing makes its responses and everything after them stale; a removed deposit
# is missing and its packing stale.
touch "$run/rain-like/s01/packing.h5"
rm "$run/grain-by-grain/s02/deposit.h5" "$run/logs/grain-by-grain/s02/deposit.h5.log"  # its cost: the other deposit's
before=$(stamp)
status
expect deposits 3 0 1; expect packings 3 1 0; expect responses 4 4 0; expect profiles 0 4 0; expect fits 0 2 0
grep -qE "^to make: 19 targets" <<<"$out" || fail "to make: expected 19 targets"
grep -qE "^cost: about [0-9]+ s of stage time summed over 13 of them, from the logs of $run/logs/ \(12 their own last run, 1 the mean of their kind and preparation\)" <<<"$out" ||
  fail "no cost from the logs"
grep -qE "not estimated: 6 with no timed log" <<<"$out" || fail "the figures' cost is not left out"
[ "$(stamp)" = "$before" ] || fail "make status changed the run folder"
echo ok
