#!/usr/bin/env bash
# overload refuses, with exit 2 and nothing written: a load point index out of range, a
# force direction pointing out of the layer, a packing that is not in equilibrium by the
# workflow's tests, and a deposit given in place of a packing.
# usage: overload_bad_input.sh BIN_DIR WORKFLOW_YAML
set -eu
source "$(dirname "$0")/stage_setup.sh" "$1" "$2"
make_packing rain-like
expect_nothing_written() {  # expect, and no output file left behind
  expect "$@"
  [ ! -e "$dir/r.h5" ] && [ ! -e "$dir/r.h5.tmp" ] || { echo "FAIL: output written"; exit 1; }
}
sed 's/figure7_load_point: .*/figure7_load_point: 7/' "$P/overload-0deg.yaml" > "$dir/lp.yaml"
expect_nothing_written 2 "overload.figure7_load_point: load point index out of range \(got 7, expected less than overload.load_points_per_sample = 2\)" -- \
  "$bin/overload" --params "$dir/lp.yaml" --in "$dir/packing.h5" --out "$dir/r.h5"
sed 's/direction_deg: .*/direction_deg: 120/' "$P/overload-0deg.yaml" > "$dir/up.yaml"
expect_nothing_written 2 "direction_deg: value out of range \(got 120" -- \
  "$bin/overload" --params "$dir/up.yaml" --in "$dir/packing.h5" --out "$dir/r.h5"
sed 's/weight_tolerance: .*/weight_tolerance: 1e-12/' "$P/overload-0deg.yaml" > "$dir/strict.yaml"
expect_nothing_written 2 "packing.h5: the packing is not in equilibrium by this workflow's tests: failing: \(3\)" -- \
  "$bin/overload" --params "$dir/strict.yaml" --in "$dir/packing.h5" --out "$dir/r.h5"
expect_nothing_written 2 "wrong kind of artifact \(got 'gsr.deposit', expected 'gsr.packing'\)" -- \
  "$bin/overload" --params "$P/overload-0deg.yaml" --in "$dir/deposit.h5" --out "$dir/r.h5"
# And the plan refuses the out-of-range index in the workflow itself.
sed 's/^  linearity_tolerance: .*/&\n  figure7_load_point: 2/' "$workflow" > "$dir/w.yaml"
expect_nothing_written 2 "overload.figure7_load_point: load point index out of range" -- \
  "$bin/plan" --params "$dir/w.yaml" --out "$dir/plan2"
echo ok
