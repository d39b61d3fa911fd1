#!/usr/bin/env bash
# What the static solve's kernels cost: one overload stage (a sample's static responses:
# the reference factorization, one back-substitution per load point, the Newton polish)
# run alternately by two builds, RUNS times each; prints each build's median wall time and
# the median of the pairwise ratios B / A.
#   bench/solve_kernels.sh BUILD_A BUILD_B PARAMS PACKING [RUNS]
# e.g. BUILD_A = build (vectorised kernels), BUILD_B = a build with -DGSR_PORTABLE_SOLVE=ON.
set -euo pipefail
a=$1 b=$2 params=$3 packing=$4 runs=${5:-5}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
seconds() {  # wall seconds of one run of BUILD's overload
  local start end
  start=$(date +%s.%N)
  "$1/bin/overload" --params "$params" --in "$packing" --out "$out/response.h5" --log-level error
  end=$(date +%s.%N)
  echo "$end - $start" | bc
}
seconds "$a" > /dev/null  # warm-up: page cache, libraries
ta=() tb=() ratio=()
for ((k = 0; k < runs; ++k)); do
  x=$(seconds "$a") y=$(seconds "$b")
  ta+=("$x") tb+=("$y") ratio+=("$(echo "scale=4; $y / $x" | bc)")
done
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
echo "A $a: median $(median "${ta[@]}") s over $runs runs"
echo "B $b: median $(median "${tb[@]}") s over $runs runs"
echo "B / A: median ratio $(median "${ratio[@]}") (pairwise, $runs pairs)"
