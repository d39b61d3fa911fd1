#!/usr/bin/env bash
# The grain-by-grain / rain-like comparison of the paper with enough statistics, for both
# placement rules (docs/results-response.md): the reports of workflows gg-ratio-drop and
# gg-ratio-surface-contact, then RUNS/gg-ratio.md with their numbers side by side and each
# report's verdicts on the paper's "typically 10 % larger" (agrees / undecided / disagrees).
# The two workflows share their rain-like keys, so the second takes the first's rain-like
# packings (scripts/share-artifacts.sh) instead of recomputing them.
# usage: scripts/gg-ratio.sh RUNS BUILD   (from Makefile.pipeline: make gg-ratio)
set -euo pipefail
[ $# = 2 ] || { echo "usage: $0 RUNS BUILD" >&2; exit 2; }
# make -n runs this recipe too (it is a recursive make): print what it would do, change nothing.
if scripts/is-dry-run.sh; then
  echo "gg-ratio: would make the reports of gg-ratio-drop and gg-ratio-surface-contact and $1/gg-ratio.md"; exit 0
fi
runs=$1 build=$2
a=gg-ratio-drop b=gg-ratio-surface-contact
pipeline() { make -f Makefile.pipeline --no-print-directory RUNS="$runs" BUILD="$build" SKIP_BUILD=1 "$@"; }

pipeline report WORKFLOW=$a
pipeline plan WORKFLOW=$b > /dev/null
scripts/share-artifacts.sh "$runs/$a" "$runs/$b" "$build/bin" rain-like
pipeline report WORKFLOW=$b

rows() {  # quantity|preparation|measured of the "Paper vs measured" table
  awk -F' [|] ' '/^## Paper vs measured/ {on = 1; next} /^## / {on = 0}
    on && /^\| / && !/^\| quantity/ && !/^\|---/ { print substr($1, 3) "|" $2 "|" $3 "|" $4 }' "$1"
}
out="$runs/gg-ratio.md"
{
  echo "# Grain-by-grain against rain-like, two placement rules"
  echo
  echo "Workflows \`$a\` (GG: vertical drop) and \`$b\` (GG: touching a grain of the outer surface);"
  samples_of() { grep -o '([0-9]* samples)' "$runs/$1/report.md" | head -1 | tr -d '()'; }
  echo "$(samples_of $a) and $(samples_of $b) per preparation; N and model of \`paper\`, 32 load points per sample."
  echo
  echo "| quantity | preparation | paper | drop | surface-contact |"
  echo "|---|---|---|---|---|"
  join -t'#' <(rows "$runs/$a/report.md" | awk -F'|' '{print $1 "@" $2 "#" $3 "#" $4}' | sort -t'#' -k1,1) \
             <(rows "$runs/$b/report.md" | awk -F'|' '{print $1 "@" $2 "#" $4}' | sort -t'#' -k1,1) |
    grep -E '^(solid fraction|contacts per grain|contact anisotropy|max abs|max h sigma_zz)' |
    awk -F'#' '{ split($1, k, "@"); printf "| %s | %s | %s | %s | %s |\n", k[1], k[2], $2, $3, $4 }'
  # Each rule's verdicts on the paper's claim, as its report states them (the ratios
  # resampled as ratios, calibrated errors, both estimators; docs/error-calibration.md).
  for w in $a $b; do
    echo
    echo "### ${w#gg-ratio-}: the paper's GG / RL claim"
    awk '/^## The paper.s GG \/ RL claim/ {on = 1; next} /^## / {on = 0} on' "$runs/$w/report.md"
  done
} > "$out.tmp" && mv "$out.tmp" "$out"
cat "$out"
