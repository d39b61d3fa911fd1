#!/usr/bin/env bash
# The sweep's stages refuse inputs that do not fit (exit 2, a message naming the file and
# what was expected, nothing written): angle-table given a packing or two fits of one
# preparation; network-stiffness given a response, two packings or a file that is not an
# artifact; stiffness-table given a packing, whole-layer and band artifacts together, or
# (--bands) profiles without a band artifact; periodic-cell given a response or a layer too
# thin for its clamps (the ci packings).
# usage: sweep_bad_input.sh SOURCE_DIR BUILD_DIR
set -eu
source "$(dirname "$0")/ci_run_setup.sh" "$1" "$2"
R=$run
expect() {  # CODE PATTERN -- COMMAND ARGS
  local want=$1 pattern=$2; shift 3
  set +e; out=$("$@" 2>&1); got=$?; set -e
  echo "$out" | tail -1
  [ "$got" = "$want" ] || { echo "FAIL: exit $got, expected $want"; exit 1; }
  grep -Eq -- "$pattern" <<<"$out" || { echo "FAIL: no /$pattern/"; exit 1; }
  [ -z "$(ls -A "$dir/out" 2>/dev/null)" ] || { echo "FAIL: output written"; exit 1; }
}
A="$build/bin/angle-table"
P="$R/rain-like/profile-0deg.h5 $R/rain-like/profile-45deg.h5"
expect 2 "packing.h5.*not an input of angle-table.*gsr.profile, gsr.fit or gsr.response" -- \
  "$A" --in $P "$R/rain-like/s01/packing.h5" --out "$dir/out"
expect 2 "two fits of one preparation" -- "$A" --in $P "$R/rain-like/fit.h5" "$R/rain-like/fit-sweep.h5" --out "$dir/out"
N="$build/bin/network-stiffness"
expect 2 "response-0deg.h5.*format.*gsr.packing" -- "$N" --in "$R/rain-like/s01/response-0deg.h5" --out "$dir/out/k.h5"
expect 2 "wrong number of inputs.*expected 1" -- "$N" --in "$R/rain-like/s01/packing.h5" "$R/rain-like/s02/packing.h5" --out "$dir/out/k.h5"
expect 2 "not an HDF5 file" -- "$N" --in "$src/workflows/ci.yaml" --out "$dir/out/k.h5"
T="$build/bin/stiffness-table"
expect 2 "packing.h5.*not an input of stiffness-table.*gsr.stiffness or gsr.profile" -- \
  "$T" --in "$R/rain-like/s01/stiffness.h5" "$R/rain-like/s01/packing.h5"
bands=$(mktemp -d)
"$N" --in "$R/rain-like/s01/packing.h5" --out "$bands/bands.h5" --bands 1 --clamp 1 --margin 0.5 2>/dev/null
expect 2 "bands.h5.*attribute 'bands'.*got 1.*expected 0" -- "$T" --in "$R/rain-like/s01/stiffness.h5" "$bands/bands.h5"
expect 2 "packing.h5.*not an input of stiffness-table --bands.*gsr.stiffness or gsr.profile" -- \
  "$T" --bands --in "$bands/bands.h5" "$R/rain-like/s01/packing.h5"
expect 2 "profile-0deg.h5.*no stiffness artifact.*network-stiffness --bands" -- "$T" --bands --in $P
rm -rf "$bands"
C="$build/bin/periodic-cell"
expect 2 "response-0deg.h5.*format.*gsr.packing" -- "$C" --in "$R/rain-like/s01/packing.h5" "$R/rain-like/s01/response-0deg.h5"
expect 2 "s02/packing.h5.*layer too thin.*mean diameters" -- "$C" --jobs 2 --in "$R/rain-like/s02/packing.h5"
expect 2 "--cell.*granular.*frictionless or frictional" -- "$C" --cell granular --in "$R/rain-like/s01/packing.h5"
echo ok
