#!/usr/bin/env bash
# The injection experiment of docs/error-calibration.md on a run folder's rain-like
# profiles: RUNDIR BIN "load directions" "sweep directions" (tags as plan.mk lists them)
# [SAMPLES: the synthetic sample counts, default 8,24].
# Writes RUNDIR/error-calibration.md: the load directions' cases, then the sweep's when
# its profiles exist (make angles), and the summaries of the constants and of the peaks.
set -euo pipefail
rundir=$1 bin=$2 directions=$3 sweep=$4 samples=${5:-8,24}
# "m45deg" -> -45, "0deg" -> 0
degrees() { local d=${1%deg}; echo "${d/m/-}"; }
files() { for d in $1; do echo "$rundir/rain-like/profile-$d.h5"; done; }
list() { local out=""; for d in $1; do out+="${out:+,}$(degrees "$d")"; done; echo "$out"; }
test -x "$bin/error_calibration" || { echo "error-calibration: $bin/error_calibration is missing (make build)" >&2; exit 2; }
args=(--directions "$(list "$directions")")
inputs=$(files "$directions")
if [ -n "$sweep" ] && [ "$sweep" != "$directions" ] && ls $(files "$sweep") > /dev/null 2>&1; then
  args+=(--directions "$(list "$sweep")")
  inputs=$(files "$sweep")
else
  echo "error-calibration: no sweep profiles (make angles WORKFLOW=...): the load directions only" >&2
fi
{
  echo "Injection experiment on \`$rundir\` (rain-like sample rows), $(date -u +%Y-%m-%d), program $("$bin/plan" --version | head -1)."
  echo
  "$bin/error_calibration" --in $inputs "${args[@]}" --realisations 150 --resamples 200 --samples "$samples"
} > "$rundir/error-calibration.md.tmp"
{ echo; echo "## Summary"; echo; awk -f "$(dirname "$0")/calibration-summary.awk" "$rundir/error-calibration.md.tmp"
  echo; echo "## Peaks: pull sd of the stated errors"; echo
  awk -f "$(dirname "$0")/peak-calibration-summary.awk" "$rundir/error-calibration.md.tmp"; } > "$rundir/error-calibration.md.summary"
cat "$rundir/error-calibration.md.summary" >> "$rundir/error-calibration.md.tmp" && rm "$rundir/error-calibration.md.summary"
mv "$rundir/error-calibration.md.tmp" "$rundir/error-calibration.md"
echo "error-calibration: wrote $rundir/error-calibration.md"
