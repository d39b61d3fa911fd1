#!/usr/bin/env bash
# prepare + equilibrate on the ci workflow's first samples: rerunning gives byte-identical
# artifacts, also under GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA (glibc's non-FMA libm).
# usage: stages_reproducible.sh BIN_DIR WORKFLOW_YAML
set -eu
bin=$1 workflow=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$bin/plan" --params "$workflow" --out "$dir/plan" --log-level warn
run() {  # run [env...]; always into the same folder, since artifacts record input paths
  local out=$dir/out
  rm -rf "$out"
  for prep in rain-like grain-by-grain; do
    env "$@" "$bin/prepare" --log-level warn --params "$dir/plan/params/prepare-$prep.yaml" --sample 1 \
      --out "$out/$prep/deposit.h5"
    env "$@" "$bin/equilibrate" --log-level warn --params "$dir/plan/params/equilibrate.yaml" \
      --in "$out/$prep/deposit.h5" --out "$out/$prep/packing.h5" 2>/dev/null
  done
  (cd "$out" && sha256sum */*.h5)
}
a=$(run)
b=$(run)
c=$(run GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA)
echo "$a"
[ "$a" = "$b" ] || { echo "FAIL: a rerun gave other bytes"; echo "$b"; exit 1; }
[ "$a" = "$c" ] || { echo "FAIL: the non-FMA run gave other bytes"; echo "$c"; exit 1; }
# The artifacts verify, and the packing records its input deposit's checksum.
"$bin/artifact-check" --in "$dir/out/rain-like/deposit.h5" "$dir/out/rain-like/packing.h5" >/dev/null
echo ok
