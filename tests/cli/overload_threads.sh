#!/usr/bin/env bash
# overload writes the same bytes with 1 and 2 threads, and on a rerun.
# usage: overload_threads.sh BIN_DIR WORKFLOW_YAML
set -eu
bin=$1 workflow=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$bin/plan" --params "$workflow" --out "$dir/plan" --log-level warn
P=$dir/plan/params
"$bin/prepare" --log-level warn --params "$P/prepare-grain-by-grain.yaml" --sample 1 --out "$dir/deposit.h5"
"$bin/equilibrate" --log-level warn --params "$P/equilibrate.yaml" --in "$dir/deposit.h5" --out "$dir/packing.h5"
sed 's/load_points_per_sample: .*/load_points_per_sample: 3/' "$P/overload-45deg.yaml" > "$dir/o.yaml"
for t in 1 2 2; do
  "$bin/overload" --log-level warn --params "$dir/o.yaml" --in "$dir/packing.h5" --out "$dir/r$t.h5" --threads $t
  sha256sum "$dir/r$t.h5" | cut -c1-64 >> "$dir/sums"
done
sort -u "$dir/sums" | wc -l | grep -qx 1 || { echo "FAIL: artifacts differ:"; cat "$dir/sums"; exit 1; }
echo "ok: $(head -1 "$dir/sums")"
