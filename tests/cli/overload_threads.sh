#!/usr/bin/env bash
# overload writes the same bytes with 1 and 2 threads, and on a rerun.
# usage: overload_threads.sh BIN_DIR WORKFLOW_YAML
set -eu
source "$(dirname "$0")/stage_setup.sh" "$1" "$2"
make_packing grain-by-grain
sed 's/load_points_per_sample: .*/load_points_per_sample: 3/' "$P/overload-45deg.yaml" > "$dir/o.yaml"
for t in 1 2 2; do
  "$bin/overload" --log-level warn --params "$dir/o.yaml" --in "$dir/packing.h5" --out "$dir/r$t.h5" --threads $t
  sha256sum "$dir/r$t.h5" | cut -c1-64 >> "$dir/sums"
done
sort -u "$dir/sums" | wc -l | grep -qx 1 || { echo "FAIL: artifacts differ:"; cat "$dir/sums"; exit 1; }
echo "ok: $(head -1 "$dir/sums")"
