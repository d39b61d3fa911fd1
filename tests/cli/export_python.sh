#!/usr/bin/env bash
# export writes plain CSV that the Python example of docs/export.md reads: on a fresh ci
# packing, the example's Z must equal the packing's microstructure/z_all and its force on
# the bottom the grains' weight (to the equilibrium tolerance); the folder holds the two
# tables only.
# usage: export_python.sh SOURCE_DIR BUILD_DIR
set -eu
src=$1
source "$src/tests/cli/stage_setup.sh" "$2/bin" "$src/workflows/ci.yaml"
make_packing rain-like
"$bin/export" --log-level warn --in "$dir/packing.h5" --out "$dir/csv"
out=$(python3 "$src/docs/examples/read_export.py" "$dir/csv")
echo "$out"
z=$(h5dump -d microstructure/z_all "$dir/packing.h5" | awk '/\(0\):/ {print $2; exit}')
want=$(awk -v z="$z" 'BEGIN {printf "Z %.6f", z}')
grep -qx "$want" <<<"$out" || { echo "FAIL: the example's Z is not the packing's ($want)"; exit 1; }
weight=$(python3 -c "
import csv, math, sys
rows = csv.DictReader(open(sys.argv[1]))
print(sum(math.pi * float(r['radius']) ** 2 for r in rows if r['fixed'] == '0'))" "$dir/csv/grains.csv")
awk -v w="$weight" '/^downward force on the bottom/ {f = $NF} END {d = (f - w) / w; if (d < 0) d = -d;
  if (d > 2e-4) {print "FAIL: bottom force " f " against weight " w; exit 1} else print "bottom force = weight to " d}' <<<"$out"
[ "$(ls "$dir/csv")" = "$(printf 'contacts.csv\ngrains.csv')" ] || { echo "FAIL: files other than the two tables"; exit 1; }
echo ok
