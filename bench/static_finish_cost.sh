#!/usr/bin/env bash
# The relaxation with and without the static finish (equilibrium.static_finish), side by
# side: for each deposit, equilibrate A (the dynamics alone) and B (with the static finish)
# run at the same time, one core each; CPU seconds, relaxation steps, and the sums' ratio A/B.
# usage: bench/static_finish_cost.sh [RUN_DIR=runs/paper] [SAMPLES="01 02 03 04"]
#   RUN_DIR holds params/equilibrate.yaml and <preparation>/sNN/deposit.h5 (a planned and
#   prepared workflow); B uses its static_finish section if it has one, else the defaults.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
RUN_DIR=${1:-$repo/runs/paper}; SAMPLES=${2:-"01 02 03 04"}
BIN=${BIN:-$repo/build/bin}
params=$RUN_DIR/params/equilibrate.yaml
[ -f "$params" ] || { echo "static_finish_cost.sh: no $params (plan the workflow first)" >&2; exit 2; }
tmp=$(mktemp -d)
# A: the section removed; B: the section kept, or the defaults added.
awk '/^  static_finish:/ {skip = 1; next} skip && /^    / {next} {skip = 0; print}' "$params" > "$tmp/a.yaml"
if grep -q '^  static_finish:' "$params"; then cp "$params" "$tmp/b.yaml"
else { cat "$tmp/a.yaml"; printf '  static_finish: {}\n'; } > "$tmp/b.yaml"; fi
run() {  # label deposit -> "cpu steps"
  /usr/bin/time -f "%U" -o "$tmp/$1.time" "$BIN/equilibrate" --params "$tmp/$1.yaml" --in "$2" --out "$tmp/$1.h5" \
    > "$tmp/$1.log" 2>&1 || { echo "static_finish_cost.sh: equilibrate $1 failed on $2 (log $tmp/$1.log)" >&2; exit 1; }
}
echo "# $(date -u +%Y-%m-%d) $("$BIN/equilibrate" --version 2>/dev/null | head -1); $(lscpu | sed -n 's/^Model name: *//p'); load $(cut -d' ' -f1 /proc/loadavg)"
printf "%-15s %-4s %10s %10s %12s %12s\n" preparation sample A_cpu_s B_cpu_s A_steps B_steps
sa=0; sb=0
for prep in rain-like grain-by-grain; do
  for s in $SAMPLES; do
    dep=$RUN_DIR/$prep/s$s/deposit.h5
    [ -f "$dep" ] || { echo "static_finish_cost.sh: no $dep" >&2; exit 2; }
    run a "$dep" & pa=$!; run b "$dep" & pb=$!; wait $pa; wait $pb
    ta=$(cat "$tmp/a.time"); tb=$(cat "$tmp/b.time")
    na=$(grep -ao 'equilibrium after [0-9]*' "$tmp/a.log" | awk '{print $3}')
    nb=$(grep -ao 'equilibrium after [0-9]*' "$tmp/b.log" | awk '{print $3}')
    printf "%-15s %-4s %10.1f %10.1f %12s %12s\n" "$prep" "s$s" "$ta" "$tb" "$na" "$nb"
    sa=$(awk -v a="$sa" -v b="$ta" 'BEGIN{print a + b}'); sb=$(awk -v a="$sa" -v b="$tb" -v s="$sb" 'BEGIN{print s + b}')
  done
done
awk -v a="$sa" -v b="$sb" 'BEGIN{printf "total CPU s: A %.1f, B %.1f, A/B %.2f\n", a, b, a / b}'
rm -rf "$tmp"
