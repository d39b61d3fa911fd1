#!/usr/bin/env bash
# equilibrate refuses a corrupted deposit.h5 (exit 2, names the dataset) and a packing
# artifact given in place of a deposit (exit 2, names both formats); a step budget too
# small fails with the tests that still fail and writes nothing.
# usage: equilibrate_bad_input.sh BIN_DIR WORKFLOW_YAML
set -eu
source "$(dirname "$0")/stage_setup.sh" "$1" "$2"
"$bin/prepare" --log-level warn --params "$P/prepare-rain-like.yaml" --sample 1 --out "$dir/deposit.h5"
# Damage one byte in the middle of the positions dataset (its offset from h5ls).
cp "$dir/deposit.h5" "$dir/bad.h5"
offset=$(h5ls -va "$dir/bad.h5/engine/x" 2>/dev/null | awk '/Address:/{print $2; exit}')
[ -n "$offset" ] || { echo "FAIL: no dataset address from h5ls"; exit 1; }
printf '\x42' | dd of="$dir/bad.h5" bs=1 seek=$((offset + 40)) conv=notrunc status=none
expect 2 "bad.h5: dataset 'engine/x': corrupted dataset" -- \
  "$bin/equilibrate" --params "$P/equilibrate.yaml" --in "$dir/bad.h5" --out "$dir/p1.h5"
[ ! -e "$dir/p1.h5" ] && [ ! -e "$dir/p1.h5.tmp" ] || { echo "FAIL: output written"; exit 1; }
# A budget of 200 steps cannot reach equilibrium: exit 1, the failing tests listed.
sed 's/max_steps: .*/max_steps: 200/' "$P/equilibrate.yaml" > "$dir/short.yaml"
expect 1 "no equilibrium within equilibrium.max_steps = 200 steps; failing: " -- \
  "$bin/equilibrate" --params "$dir/short.yaml" --in "$dir/deposit.h5" --out "$dir/p2.h5"
[ ! -e "$dir/p2.h5" ] && [ ! -e "$dir/p2.h5.tmp" ] || { echo "FAIL: output written"; exit 1; }
# A deposit of the wrong kind.
"$bin/equilibrate" --log-level warn --params "$P/equilibrate.yaml" --in "$dir/deposit.h5" --out "$dir/packing.h5" 2>/dev/null
expect 2 "wrong kind of artifact.*'gsr.packing'.*'gsr.deposit'" -- \
  "$bin/equilibrate" --params "$P/equilibrate.yaml" --in "$dir/packing.h5" --out "$dir/p3.h5"
echo ok
