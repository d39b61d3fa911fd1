#!/usr/bin/env bash
# The fast model's grain-by-grain deposition (held grains, its own step, re-expressed at the
# workflow's step for the relaxation; workflows/paper.yaml) gives the same bits on another
# machine: sample 1 of a 600-grain pile with the keys of `paper`, deposited and relaxed
# twice, the second time with the integrator's baseline (SSE2) loops and glibc's non-FMA libm paths
# (on a CPU without AVX2 or FMA the mask changes nothing and only the width differs).
# usage: fast_deposition_reproducible.sh SOURCE_DIR BUILD_DIR
set -eu
src=$1 bin=$2/bin
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# ci's physics with paper's grain-by-grain keys, one sample, one preparation.
sed -e 's/^name: ci/name: fastdep/' -e 's/^samples: 2/samples: 1/' -e 's/^  count: 120/  count: 600/' \
    -e 's/^preparations: .*/preparations: [grain-by-grain]/' "$src/workflows/ci.yaml" > "$dir/fastdep.yaml"
awk '/^grain_by_grain:/ && !done { print; while ((getline line < "'"$src"'/workflows/paper.yaml") > 0) {
       if (line ~ /^grain_by_grain:/) on = 1; else if (on && line !~ /^  /) on = 0;
       if (on && line !~ /^grain_by_grain:/ && line !~ /steps_between_grains: 100/) print line }
     done = 1; next } { print }' "$dir/fastdep.yaml" > "$dir/w.yaml"
mv "$dir/w.yaml" "$dir/fastdep.yaml"
grep -q "depth_over_d_max" "$dir/fastdep.yaml" && grep -q "steps_per_contact_time: 35" "$dir/fastdep.yaml" ||
  { echo "FAIL: the paper's grain_by_grain keys did not reach the test workflow"; cat "$dir/fastdep.yaml"; exit 1; }
"$bin/plan" --log-level warn --params "$dir/fastdep.yaml" --out "$dir/run"
p=$dir/run/params
run() {  # run NAME [env...]: deposit and relax sample 1 into $dir/NAME-*.h5
  local name=$1; shift
  env "$@" "$bin/prepare" --params "$p/prepare-grain-by-grain.yaml" --sample 1 --out "$dir/$name-deposit.h5" > "$dir/$name.log" 2>&1 &&
  env "$@" "$bin/equilibrate" --params "$p/equilibrate.yaml" --in "$dir/$name-deposit.h5" --out "$dir/$name-packing.h5" >> "$dir/$name.log" 2>&1 ||
    { cat "$dir/$name.log"; exit 1; }
}
run a
run b GSR_VECTOR_WIDTH=baseline GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA
held=$(sed -n 's/.* \([0-9][0-9]*\) grains held at the end.*/\1/p' "$dir/a.log")
echo "grains held at the end: ${held:-none}"
[ "${held:-0}" -gt 0 ] || { echo "FAIL: no grain was held; the test does not exercise the held deposition"; cat "$dir/a.log"; exit 1; }
for f in deposit packing; do
  da=$("$bin/artifact-check" --in "$dir/a-$f.h5" | awk '{print $NF}')
  db=$("$bin/artifact-check" --in "$dir/b-$f.h5" | awk '{print $NF}')
  echo "$f: $da / $db"
  [ "$da" = "$db" ] || { echo "FAIL: $f.h5 differs between the two machines"; exit 1; }
done
echo ok
