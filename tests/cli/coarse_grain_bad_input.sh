#!/usr/bin/env bash
# coarse-grain refuses, with exit 2 and nothing written, the same sample given twice (as
# the same file or as a copy): it would count one sample twice.
# usage: coarse_grain_bad_input.sh BIN_DIR WORKFLOW_YAML
set -eu
source "$(dirname "$0")/stage_setup.sh" "$1" "$2"
make_packing rain-like
sed 's/load_points_per_sample: .*/load_points_per_sample: 1/' "$P/overload-0deg.yaml" > "$dir/o.yaml"
"$bin/overload" --log-level warn --params "$dir/o.yaml" --in "$dir/packing.h5" --out "$dir/r.h5"
cp "$dir/r.h5" "$dir/copy.h5"
for second in "$dir/r.h5" "$dir/copy.h5"; do
  expect 2 "sample: two responses of the same sample \(got 1" -- \
    "$bin/coarse-grain" --params "$P/coarse-grain.yaml" --in "$dir/r.h5" "$second" --out "$dir/p.h5"
  [ ! -e "$dir/p.h5" ] && [ ! -e "$dir/p.h5.tmp" ] || { echo "FAIL: output written"; exit 1; }
done
echo ok
