#!/usr/bin/env bash
# The h5py example of the README (docs/examples/read_artifacts.py) on a ci study, with
# Debian's Python: every packing and profile read, each shear maximum equal to the one
# profile-table prints in profiles.md, and the provenance line present.
# usage: read_artifacts_python.sh SOURCE_DIR BUILD_DIR
set -u
source "$1/tests/cli/ci_run_setup.sh" "$1" "$2"
out=$(/usr/bin/python3 "$src/docs/examples/read_artifacts.py" "$run") || { echo "FAIL: the example failed"; exit 1; }
echo "$out"
packings=$(ls "$run"/*/s*/packing.h5 | wc -l)
[ "$(grep -c 'packing.h5: .* grains, Z ' <<<"$out")" = "$packings" ] || { echo "FAIL: not every packing read"; exit 1; }
checked=0
# profiles.md rows: | preparation | load | used | excluded | h | l | max zz | max |xz| |
while IFS='|' read -r _ prep load _ _ _ _ _ xz _; do
  prep=$(echo $prep) load=$(echo $load) xz=$(echo $xz)
  line=$(grep "^$prep/profile-$load.h5: " <<<"$out") || { echo "FAIL: no line for $prep $load"; exit 1; }
  grep -q "max |h sigma_xz / F0| $xz +- " <<<"$line" || { echo "FAIL: $prep $load: profiles.md has $xz, the example: $line"; exit 1; }
  checked=$((checked + 1))
done < <(grep -E '^\| (rain-like|grain-by-grain) \|' "$run/profiles.md")
[ "$checked" -gt 0 ] || { echo "FAIL: no profile rows in profiles.md"; exit 1; }
grep -q '^provenance of .*: stage coarse-grain, program [0-9a-f]' <<<"$out" || { echo "FAIL: no provenance line"; exit 1; }
echo "ok: $packings packings, $checked shear maxima as profiles.md has them"
