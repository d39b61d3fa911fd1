#!/usr/bin/env bash
# The contact-law study (docs/results-contact-law.md): the studies (report and stiffness
# measurement) of workflows contact-law-base, -mu0.3, -mu1, -kt0.7 (one contact key changed
# each) and -hertz (the Hertz-Mindlin law), then RUNS/contact-law.md with their packings, elastic constants and GG / RL
# ratios side by side, every number and verdict as its own report or stiffness table
# states it. contact-law-base takes the packings of gg-ratio-drop and gg-held-no-release
# that it shares with them, where those runs exist (scripts/share-artifacts.sh).
# usage: scripts/contact-law.sh RUNS BUILD   (from Makefile.pipeline: make contact-law)
set -euo pipefail
[ $# = 2 ] || { echo "usage: $0 RUNS BUILD" >&2; exit 2; }
workflows="contact-law-base contact-law-mu0.3 contact-law-mu1 contact-law-kt0.7 contact-law-hertz"
if scripts/is-dry-run.sh; then
  echo "contact-law: would make the studies of $workflows and $1/contact-law.md"; exit 0
fi
runs=$1 build=$2
source scripts/report-cells.sh
pipeline() { make -f Makefile.pipeline --no-print-directory RUNS="$runs" BUILD="$build" SKIP_BUILD=1 "$@"; }

for w in $workflows; do
  pipeline plan WORKFLOW=$w > /dev/null
  if [ $w = contact-law-base ]; then
    for from in gg-ratio-drop gg-held-no-release; do
      [ -f "$runs/$from/plan.mk" ] && scripts/share-artifacts.sh "$runs/$from" "$runs/$w" "$build/bin" rain-like grain-by-grain
    done
  fi
  pipeline study WORKFLOW=$w
done

# The "measured" column of a report's "Paper vs measured" row (quantity, preparation),
# without the bootstrap's bias (stated in the report).
measured() {
  awk -F' [|] ' -v q="$2" -v p="$3" '/^## Paper vs measured/ {on = 1; next} /^## / {on = 0}
    on && substr($1, 3) == q && $2 == p { v = $4; sub(/ \(bias [^)]*\)/, "", v); sub(/ \([0-9]+ samples\)/, "", v)
      sub(/, chi2\/dof [0-9.]+/, "", v); print v }' "$1"
}
# One column of the network-stiffness summary (preparation, column number: 3 = C11/C33).
network() {
  awk -F' [|] ' -v p="$2" -v c="$3" '/^\| preparation \| samples \| C11\/C33/ {on = 1; next} on && !/^\|/ {on = 0}
    on && substr($1, 3) == p { v = $c; sub(/ *[|]$/, "", v); print v }' "$1"
}
# "a +- ea (...)" minus "b +- eb (...)": the difference, its error, and whether it is
# within 2 errors of 0 (agrees) or not (disagrees).
difference() {
  awk -v x="$1" -v y="$2" 'BEGIN { split(x, a, " "); split(y, b, " ")
    if (a[2] != "+-" || b[2] != "+-") { printf "-"; exit }  # a ratio without an error (or none)
    d = a[1] - b[1]; e = sqrt(a[3]^2 + b[3]^2)
    v = (d < 2 * e && -d < 2 * e) ? "agrees" : "disagrees"
    if (x y ~ /rejected/) v = v ", on a rejected fit"
    printf "%+.3f +- %.3f (%s)", d, e, v }'
}
law_of() {  # the normal law, mu and k_t / k_n of a workflow file
  awk '/^  mu:/ {mu = $2} /^  kt_over_kn:/ {kt = $2} /^  normal_law: hertz/ {law = "Hertz-Mindlin, "}
    END {printf "%smu %s, k_t/k_n %s", law, mu, kt}' "workflows/$1.yaml"
}
out="$runs/contact-law.md"
{
  echo "# The contact law: packings, elastic constants and the GG / RL ratio"
  echo
  echo "The model of \`gg-ratio-drop\` (N = 3600, t_c/50, vertical drop, 32 load points per sample), 8 + 8 samples per law;"
  echo "the linear law unless named (Hertz-Mindlin: its stiffness matched at the linear packings' mean overlap)."
  echo "Errors as the reports and stiffness tables state them (calibrated, docs/error-calibration.md)."
  echo "Network constants: the static stiffness of each packing's contact network (stiffness.md);"
  echo "fitted constants: the orthotropic fit of the response profiles (report.md)."
  echo
  echo "| workflow | law | preparation | phi (bulk) | Z | a4 | network C11/C33 | network C13/C33 | network C55/C33 | fitted C11/C33 | fitted C55/C33 | fit chi2/dof |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
  for w in $workflows; do
    r="$runs/$w/report.md" s="$runs/$w/stiffness.md"
    for p in rain-like grain-by-grain; do
      echo "| \`$w\` | $(law_of $w) | $p | $(measured "$r" "solid fraction (bulk)" $p) | $(measured "$r" "contacts per grain Z" $p)" \
        "| $(measured "$r" "contact anisotropy a4" $p) | $(network "$s" $p 3) | $(network "$s" $p 4) | $(network "$s" $p 6)" \
        "| $(measured "$r" "orthotropic C11 / C33, all directions" $p) | $(measured "$r" "orthotropic C55 / C33, all directions" $p) | $(report_chi2 "$r" $p) |"
    done
  done
  echo
  echo "GG / RL of the shear maximum |h sigma_xz / F0|, each with its report's verdict on the paper's 1.1 against 1"
  echo "(agrees: 1.1 and not 1; undecided: both; disagrees: not 1.1; fit rejected: an orthotropic fit the ratio rests on is rejected, not judged):"
  echo
  echo "| workflow | law | 0 deg, raw maximum | 0 deg, orthotropic curve | 45 deg, raw maximum | 45 deg, orthotropic curve |"
  echo "|---|---|---|---|---|---|"
  for w in $workflows; do
    r="$runs/$w/report.md"
    echo "| \`$w\` | $(law_of $w) | $(report_ratio "$r" "0 deg" raw) | $(report_ratio "$r" "0 deg" maximum) | $(report_ratio "$r" "45 deg" raw) | $(report_ratio "$r" "45 deg" maximum) |"
  done
  echo
  echo "Each law's ratio minus the base law's (\`contact-law-base\`), the error the two errors added in quadrature"
  echo "(the samples of two laws are separate simulations): agrees (within 2 errors of the base law's) or disagrees:"
  echo
  echo "| workflow | 0 deg, raw maximum | 0 deg, orthotropic curve | 45 deg, raw maximum | 45 deg, orthotropic curve |"
  echo "|---|---|---|---|---|"
  base="$runs/contact-law-base/report.md"
  for w in ${workflows#contact-law-base }; do
    r="$runs/$w/report.md" row="| \`$w\`"
    for d in "0 deg|raw" "0 deg|maximum" "45 deg|raw" "45 deg|maximum"; do
      row="$row | $(difference "$(report_ratio "$r" "${d%|*}" "${d#*|}")" "$(report_ratio "$base" "${d%|*}" "${d#*|}")")"
    done
    echo "$row |"
  done
} > "$out.tmp" && mv "$out.tmp" "$out"
cat "$out"
