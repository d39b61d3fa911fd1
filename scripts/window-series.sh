#!/usr/bin/env bash
# The coarse-graining window's effect on what a workflow's report concludes: the workflow's
# report again at each window width ell / d (coarse_grain.window_over_mean_diameter), from
# the run's own packings and responses (scripts/share-artifacts.sh; only coarse-grain,
# elastic-fit and report run), then OUT/window-series.md with the GG / RL ratios, their
# verdicts and the fits' chi2 against ell / d (docs/results-response.md).
# usage: scripts/window-series.sh RUNS BUILD WORKFLOW OUT "WINDOWS"
#   (from Makefile.pipeline: make window-series WORKFLOW=W WINDOWS="3.75 7.5 15")
set -euo pipefail
[ $# = 5 ] || { echo "usage: $0 RUNS BUILD WORKFLOW OUT \"WINDOWS\"" >&2; exit 2; }
runs=$1 build=$2 w=$3 out=$4 windows=$5
if scripts/is-dry-run.sh; then
  echo "window-series: would make the report of $w at ell / d = $windows in $out"; exit 0
fi
for f in report.md plan.mk; do
  [ -f "$runs/$w/$f" ] || { echo "window-series: no $runs/$w/$f; make the run first: make -f Makefile.pipeline report WORKFLOW=$w" >&2; exit 2; }
done
[ -n "${windows// /}" ] || { echo "window-series: WINDOWS is empty: expected window widths ell / d, e.g. WINDOWS=\"3.75 7.5 15\"" >&2; exit 2; }
for l in $windows; do
  awk -v l="$l" 'BEGIN { exit !(l ~ /^[0-9]+([.][0-9]+)?$/ && l > 0) }' ||
    { echo "window-series: WINDOWS: '$l' is not a window width ell / d (a number > 0)" >&2; exit 2; }
done
# The run's own plan options (SAMPLES=, SET=, ... of this make, passed on through MAKEFLAGS)
# with the window added to its SET.
source scripts/report-cells.sh
pipeline() { make -f Makefile.pipeline --no-print-directory BUILD="$build" SKIP_BUILD=1 WORKFLOW="$w" "$@"; }
preps=$(sed -n 's/^PLAN_PREPARATIONS := //p' "$runs/$w/plan.mk")
for l in $windows; do
  r="$out/ell-$l" set="${SET:+$SET }coarse_grain.window_over_mean_diameter=$l"
  pipeline plan RUNS="$r" SET="$set" > /dev/null
  scripts/share-artifacts.sh "$runs/$w" "$r/$w" "$build/bin" $preps
  # Only the window differs, so no packing or response is to be computed; if one is (the
  # run is out of date, or was planned with other options), say so instead of simulating.
  would=$(pipeline -n report RUNS="$r" SET="$set")
  if grep -qE "/bin/(prepare|equilibrate|overload) " <<<"$would"; then
    echo "window-series: $r/$w would compute packings or responses: $runs/$w is not up to date" \
      "(make -f Makefile.pipeline report WORKFLOW=$w) or was planned with other options" >&2
    exit 2
  fi
  pipeline report RUNS="$r" SET="$set"
done

{
  echo "# The coarse-graining window: workflow \`$w\`"
  echo
  echo "The report of \`$w\` at each window width ell / d (its packings and responses; calibrated errors and verdicts"
  echo "as the reports state them: agrees = 1.1 and not 1, undecided = both, disagrees = not 1.1; fit rejected = an"
  echo "orthotropic fit the ratio rests on is rejected, not judged)."
  echo
  echo "| ell / d | 0 deg, raw maximum | 0 deg, orthotropic curve | 45 deg, raw maximum | 45 deg, orthotropic curve | orthotropic chi2/dof, GG | orthotropic chi2/dof, RL |"
  echo "|---|---|---|---|---|---|---|"
  for l in $windows; do
    f="$out/ell-$l/$w/report.md"
    echo "| $l | $(report_ratio "$f" "0 deg" raw) | $(report_ratio "$f" "0 deg" maximum) | $(report_ratio "$f" "45 deg" raw) | $(report_ratio "$f" "45 deg" maximum) | $(report_chi2 "$f" grain-by-grain) | $(report_chi2 "$f" rain-like) |"
  done
} > "$out/window-series.md.tmp" && mv "$out/window-series.md.tmp" "$out/window-series.md"
cat "$out/window-series.md"
