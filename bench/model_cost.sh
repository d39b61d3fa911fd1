#!/usr/bin/env bash
# Cost of one packing against its size: the exact procedure (workflows/paper-exact.yaml)
# against the fast model (workflows/paper.yaml, docs/fast-model.md), or any other pair of
# workflows (env MODELS="A B", files workflows/A.yaml and workflows/B.yaml; or one, MODELS=A).
# For each N, sample 1 of each preparation, prepare + equilibrate + overload (the first
# load direction's response), CPU seconds (user + sys) and peak memory of each stage, then
# the exponent b of CPU ~ N^b between consecutive sizes. With env DAT=FILE the rows are
# appended to FILE too (one line per model, preparation and N), for
# bench/plot_cost_vs_n.sh, which fits b over all sizes and draws cost against N. The two
# models run side by side (one, then the other, for each N and preparation), one stage at a
# time, so their ratio is measured on the same machine in the same minutes.
# usage: bench/model_cost.sh [N ...]   (default 900 3600; env BIN, default <repo>/build/bin;
#        PREPARATIONS, default "grain-by-grain rain-like")
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
BIN=${BIN:-$repo/build/bin}
sizes=("$@"); [ ${#sizes[@]} -gt 0 ] || sizes=(900 3600)
read -r -a models <<< "${MODELS:-paper-exact paper}"
[ ${#models[@]} = 1 ] || [ ${#models[@]} = 2 ] || { echo "MODELS: expected one or two workflow names, got '${MODELS:-}'" >&2; exit 2; }
read -r -a preparations <<< "${PREPARATIONS:-grain-by-grain rain-like}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "# $(date -u +%F) $("$BIN/prepare" --version); $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores," \
     "L1d $(getconf LEVEL1_DCACHE_SIZE) B, L2 $(getconf LEVEL2_CACHE_SIZE) B; load $(cut -d' ' -f1 /proc/loadavg)"
timed() {  # timed LABEL command...: appends "LABEL cpu_s peak_kB" to $tmp/times
  local label=$1; shift
  /usr/bin/time -f "%U %S %M" -o "$tmp/t" "$@" > /dev/null 2>&1 || { echo "failed: $*" >&2; exit 1; }
  read -r user sys peak < "$tmp/t"
  echo "$label $(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.2f", u + s }') $peak" >> "$tmp/times"
}
for n in "${sizes[@]}"; do
  for model in "${models[@]}"; do
    sed "s/^  count: .*/  count: $n/" "$repo/workflows/$model.yaml" > "$tmp/$model-$n.yaml"
    "$BIN/plan" --log-level warn --params "$tmp/$model-$n.yaml" --out "$tmp/$model-$n"
  done
  for prep in "${preparations[@]}"; do
    for model in "${models[@]}"; do
      p=$tmp/$model-$n/params
      timed "$model $prep $n prepare" "$BIN/prepare" --params "$p/prepare-$prep.yaml" --sample 1 --out "$tmp/d.h5"
      timed "$model $prep $n equilibrate" "$BIN/equilibrate" --params "$p/equilibrate.yaml" --in "$tmp/d.h5" --out "$tmp/p.h5"
      overload=$(ls "$p"/overload-*.yaml | head -1)
      timed "$model $prep $n overload" "$BIN/overload" --params "$overload" --in "$tmp/p.h5" --out "$tmp/r.h5"
      rm -f "$tmp/d.h5" "$tmp/p.h5" "$tmp/r.h5"
    done
  done
done
printf "%-12s %-15s %7s %12s %14s %10s %10s\n" model preparation N "prepare_cpu_s" "equilibrate_cpu_s" "peak_MB" "overload_cpu_s"
awk '{ key = $1 " " $2 " " $3; cpu[key, $4] = $5; if ($6 > peak[key]) peak[key] = $6; order[key] = NR }
     END { for (k in order) print order[k], k, cpu[k, "prepare"], cpu[k, "equilibrate"], peak[k] / 1024, cpu[k, "overload"] }' "$tmp/times" |
  sort -n | awk '{ printf "%-12s %-15s %7d %12.1f %14.1f %10.0f %10.1f\n", $2, $3, $4, $5, $6, $7, $8 }' | tee "$tmp/table"
[ -z "${DAT:-}" ] || cat "$tmp/table" >> "$DAT"
echo "# exponent b of (prepare + equilibrate) CPU ~ N^b between consecutive sizes:"
awk '{ c = $4 + $5; key = $1 " " $2; if (key in last) printf "#   %-12s %-15s N %d -> %d: b = %.2f\n", $1, $2, lastn[key], $3, log(c / last[key]) / log($3 / lastn[key]); last[key] = c; lastn[key] = $3 }' "$tmp/table"
[ ${#models[@]} = 2 ] || exit 0
echo "# ${models[1]} / ${models[0]} CPU, per size and preparation:"
awk -v a0="${models[0]}" -v a1="${models[1]}" '{ c[$1, $2, $3] = $4 + $5; seen[$2 " " $3] = 1 }
     END { for (k in seen) { split(k, a, " "); printf "#   %-15s N %6d: %.2f\n", a[1], a[2], c[a1, a[1], a[2]] / c[a0, a[1], a[2]] } }' "$tmp/table" | sort
