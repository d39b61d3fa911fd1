#!/usr/bin/env bash
# Large N: one grain-by-grain packing of N discs by the fast model (paper-N, the keys of
# workflows/paper.yaml but the size) and one by the exact procedure (paper-exact-N, those of
# workflows/paper-exact.yaml), made by `make packings` (or TARGET=figure9: their response
# profiles too), then printed side by side: each stage's wall time, phi_bulk, Z, a2 and a4
# of the whole layer and of 4 height bands, and the fast model's difference from the exact
# procedure in units of the error of a difference of two packings.
#
# That error is calibrated where an ensemble of that N exists: sqrt(2) times the error of one
# packing, which is sqrt(n) times the calibrated error of the mean over the n = 8 grain-by-grain
# packings of gg-held-no-release-N (docs/generated/gg-held-no-release-N/packings.md, printed to
# one significant figure; docs/error-calibration.md). That ensemble's protocol (held, never
# released) is not the fast model's: the spread of one packing is taken to be alike. The bands
# have no calibrated error and no verdict. The paper's phi and Z (N = 3600) are printed by
# packing-summary beside ours.
#
# The scenes' files are written to RUNS/large-n/; an interrupted deposition or relaxation goes on
# from its checkpoint when the script is run again. MODELS="paper" makes the fast model's only
# (N = 57600: some 2 h of deposition and 1 h of relaxation on one core, docs/measurements.md).
# usage: bench/large_n.sh [N]   (default 14400; env RUNS (default runs), BUILD (default build),
#        SKIP_BUILD, TARGET (default packings), MODELS (default "paper-exact paper"), LOAD_POINTS
#        (load points per response in every scene; default 32 for paper, the workflow's for the rest),
#        PARALLEL=1 to make the scenes at once, JOBS stages at once in each, default 1)
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
n=${1:-14400}
RUNS=${RUNS:-runs} BUILD=${BUILD:-build} TARGET=${TARGET:-packings}
read -r -a models <<< "${MODELS:-paper-exact paper}"
cd "$repo"
bin=$BUILD/bin
mkdir -p "$RUNS/large-n"
scene_file() { echo "$RUNS/large-n/$1-$n.yaml"; }
for model in "${models[@]}"; do
  [ -f "workflows/$model.yaml" ] || { echo "large_n.sh: MODELS: no workflows/$model.yaml" >&2; exit 2; }
  # One grain-by-grain packing of N; a fast-model profile of one packing takes 32 load points
  # (LOAD_POINTS: that many in every scene).
  points=${LOAD_POINTS:-$([ "$model" = paper ] && echo 32 || echo)}
  sed -e "1i # Written by bench/large_n.sh from workflows/$model.yaml: one grain-by-grain packing of N = $n." \
      -e "s/^name: .*/name: $model-$n/" -e "s/^samples: .*/samples: 1/" \
      -e "s/^preparations: .*/preparations: [grain-by-grain]/" -e "s/^  count: .*/  count: $n/" \
      -e "$([ -n "$points" ] && echo "s/^  load_points_per_sample: .*/  load_points_per_sample: $points/" || echo '')" \
      "workflows/$model.yaml" > "$(scene_file "$model").new"
  # Rewritten only when it changes, so that make sees no newer workflow.
  if cmp -s "$(scene_file "$model").new" "$(scene_file "$model")"; then rm "$(scene_file "$model").new"
  else mv "$(scene_file "$model").new" "$(scene_file "$model")"; fi
done
make_scene() {
  make -f Makefile.pipeline --no-print-directory "$TARGET" -j"${JOBS:-1}" WORKFLOW="$1-$n" WORKFLOW_FILE="$(scene_file "$1")" \
    RUNS="$RUNS" BUILD="$BUILD" ${SKIP_BUILD:+SKIP_BUILD=1} > "$RUNS/large-n/$1-$n.make.log" 2>&1 ||
    { tail -n 20 "$RUNS/large-n/$1-$n.make.log"; echo "large_n.sh: make $TARGET of $1-$n failed" >&2; exit 1; }
}
if [ -n "${PARALLEL:-}" ]; then
  pids=()
  for model in "${models[@]}"; do make_scene "$model" & pids+=($!); done
  for p in "${pids[@]}"; do wait "$p"; done
else
  for model in "${models[@]}"; do make_scene "$model"; done
fi

echo "# $(date -u +%F) $("$bin/prepare" --version); $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; N = $n, grain-by-grain sample 1"
wall() { tail -n 1 "$RUNS/$1-$n/logs/grain-by-grain/s01/$2.log" | sed -n 's/.*exit 0 after \([0-9.]*\) s$/\1/p'; }
echo
echo "| scene | deposition wall s | relaxation wall s |"
echo "|---|---|---|"
for model in "${models[@]}"; do echo "| $model-$n | $(wall "$model" deposit.h5) | $(wall "$model" packing.h5) |"; done
declare -A value
for model in "${models[@]}"; do
  packing=$RUNS/$model-$n/grain-by-grain/s01/packing.h5
  "$bin/packing-summary" --log-level warn --in "$packing" --out "$RUNS/large-n/summary-$model" > "$RUNS/large-n/$model-$n.md"
  "$bin/packing-summary" --log-level warn --in "$packing" --out "$RUNS/large-n/summary-$model" --bands 4 > "$RUNS/large-n/$model-$n-bands.md"
  echo
  echo "$model-$n:"
  echo
  grep '^|' "$RUNS/large-n/$model-$n.md"
  echo
  grep '^|' "$RUNS/large-n/$model-$n-bands.md"
  if [ -f "$RUNS/$model-$n/profiles.md" ]; then echo; cat "$RUNS/$model-$n/profiles.md"; fi  # TARGET=figure9
  # phi_bulk, Z, a2, a4 of the whole layer: columns 3, 5, 9 and 10 of the table's row.
  row=$(grep '^| grain-by-grain' "$RUNS/large-n/$model-$n.md")
  value[$model,phi]=$(echo "$row" | awk -F'|' '{print $4+0}')
  value[$model,Z]=$(echo "$row" | awk -F'|' '{print $6+0}')
  value[$model,a2]=$(echo "$row" | awk -F'|' '{print $10+0}')
  value[$model,a4]=$(echo "$row" | awk -F'|' '{print $11+0}')
done
[ ${#models[@]} = 2 ] || exit 0
ensemble=docs/generated/gg-held-no-release-$n/packings.md
echo
echo "${models[1]}-$n - ${models[0]}-$n, in units of the error of a difference of two packings:"
echo
if [ ! -f "$ensemble" ]; then
  echo "no ensemble of N = $n ($ensemble): no calibrated error, no verdict"
  exit 0
fi
row=$(grep '^| grain-by-grain' "$ensemble")
samples=$(echo "$row" | awk -F'|' '{print $3+0}')
echo "| quantity | ${models[0]} | ${models[1]} | difference | error (sqrt(2 n) x the mean's, n = $samples) | difference / error | within 2 errors |"
echo "|---|---|---|---|---|---|---|"
for q in phi:4 Z:6 a2:10 a4:11; do
  name=${q%%:*} column=${q##*:}
  se=$(echo "$row" | awk -F'|' -v c="$column" '{ split($c, a, "[+][-]"); print a[2] + 0 }')
  awk -v q="$name" -v a="${value[${models[0]},$name]}" -v b="${value[${models[1]},$name]}" -v se="$se" -v n="$samples" 'BEGIN {
    e = sqrt(2 * n) * se; z = (b - a) / e
    printf "| %s | %.4g | %.4g | %+.4f | %.4f | %+.1f | %s |\n", q, a, b, b - a, e, z, (z <= 2 && z >= -2) ? "yes" : "no" }'
done
