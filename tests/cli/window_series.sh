#!/usr/bin/env bash
# make window-series remakes a run's report at other coarse-graining windows from the run's
# own packings and responses (scripts/share-artifacts.sh): no prepare, equilibrate or
# overload runs, and a second make runs nothing; at the workflow's own window it remakes the
# run's report byte for byte; another window changes the profiles; an out-of-date run, a
# bad or empty WINDOWS and a missing run exit 2; so does make size-series given one layer
# thickness or a window without its report.
# usage: window_series.sh SOURCE_DIR BUILD_DIR
set -u
source "$(dirname "$0")/ci_run_setup.sh" "$1" "$2"
fail() { echo "FAIL: $*"; exit 1; }
mk() { make -f Makefile.pipeline --no-print-directory WORKFLOW=ci SKIP_BUILD=1 BUILD="$build" RUNS="$dir/runs" "$@"; }

own=$(awk '/window_over_mean_diameter:/ {print $2}' workflows/ci.yaml)
out=$(mk window-series WINDOWS="3.75 $own" 2>&1) || fail "window-series: exit $?: $out"
series=$dir/runs/windows-ci
for kind in prepare equilibrate overload; do
  ! grep -q "^\[[0-9]*/[0-9]*\] $kind " <<<"$out" || fail "a $kind stage ran: the packings and responses were not shared"
done
for l in 3.75 "$own"; do
  r=$series/ell-$l/ci
  [ -f "$r/report.md" ] || fail "ell $l: no report"
  cmp -s "$r/rain-like/s01/response-0deg.h5" "$run/rain-like/s01/response-0deg.h5" || fail "ell $l: the response is not the run's"
  # The shared files are up to date where they were copied to: a second make runs nothing.
  again=$(make -f Makefile.pipeline --no-print-directory WORKFLOW=ci SKIP_BUILD=1 BUILD="$build" RUNS="$series/ell-$l" \
          SET="coarse_grain.window_over_mean_diameter=$l" report 2>&1) || fail "ell $l: make report again: $again"
  ! grep -q "^\[[0-9]*/[0-9]*\] " <<<"$again" || fail "ell $l: make report again ran stages: $again"
done
cmp -s "$series/ell-$own/ci/report.md" "$run/report.md" || fail "the report at the workflow's own window is not the run's"
if cmp -s "$series/ell-3.75/ci/rain-like/profile-0deg.h5" "$run/rain-like/profile-0deg.h5"; then
  fail "the profile at window 3.75 is the run's"
fi
grep -q "^| 3.75 | [0-9]" "$series/window-series.md" || { cat "$series/window-series.md"; fail "no row for 3.75 in window-series.md"; }

# A run that is out of date (a newer packing than its responses) is not simulated again
# in the series' folders: it is refused.
touch "$run/rain-like/s01/packing.h5"
out=$(mk window-series WINDOWS="15" 2>&1); code=$?
[ $code = 2 ] && grep -q "would compute packings or responses" <<<"$out" || fail "stale run: exit $code: $out"
[ ! -f "$series/ell-15/ci/report.md" ] || fail "stale run: a report was made"

# make size-series reads these reports: one layer thickness, or a window without its
# report, is refused (exit 2) and leaves no file.
out=$(mk size-series SIZE_SERIES="ci:3.75 ci:$own" 2>&1); code=$?
[ $code = 2 ] && grep -q "has 1 layer thickness, a line needs at least 2" <<<"$out" || fail "one size: exit $code: $out"
out=$(mk size-series SIZE_SERIES="ci:30" 2>&1); code=$?
[ $code = 2 ] && grep -q "ell-30/ci/report.md is missing" <<<"$out" || fail "no window report: exit $code: $out"
[ -z "$(ls "$dir/runs" | grep size-series)" ] || fail "size-series left a file"

# Bad input: a window that is not a number, no window, a workflow without a run.
out=$(mk window-series WINDOWS="3.75 wide" 2>&1); code=$?
[ $code = 2 ] && grep -q "WINDOWS: 'wide' is not a window width" <<<"$out" || fail "bad WINDOWS: exit $code: $out"
out=$(mk window-series WINDOWS="" 2>&1); code=$?
[ $code = 2 ] && grep -q "WINDOWS is empty" <<<"$out" || fail "empty WINDOWS: exit $code: $out"
out=$(mk window-series RUNS="$dir/none" 2>&1); code=$?
[ $code = 2 ] && grep -q "no $dir/none/ci/report.md" <<<"$out" || fail "no run: exit $code: $out"
echo "ok"
