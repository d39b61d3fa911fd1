#!/usr/bin/env bash
# Makefile.pipeline reruns exactly what a change concerns (shown with make -n after the
# plan has rewritten the parameter files): a fit setting -> elastic-fit only; the
# coarse-graining window -> coarse-grain and elastic-fit; a contact parameter ->
# everything from prepare on; a rebuilt stage binary -> what it produced and downstream.
# And a corrupted intermediate artifact stops make at the next stage with exit code 2.
# usage: make_reruns_what_changed.sh SOURCE_DIR BUILD_DIR
set -eu
src=$1 build=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$src"
cp workflows/ci.yaml "$dir/ci.yaml"
cp -a "$build/bin" "$dir/bin-copy"
mkdir -p "$dir/build" && mv "$dir/bin-copy" "$dir/build/bin"
mk() { make -f Makefile.pipeline --no-print-directory WORKFLOW=ci WORKFLOW_FILE="$dir/ci.yaml" SKIP_BUILD=1 \
          BUILD="$dir/build" RUNS="$dir/runs" "$@"; }
mk figures -j2 > "$dir/full.log" 2>&1 || { cat "$dir/full.log"; exit 1; }
# What would run, as the list of stage executables named in make -n's commands.
would_run() { mk plan > /dev/null 2>&1; mk -n figures 2>/dev/null | grep -oE 'bin/[a-z-]+ --params' | sed 's|bin/||; s| --params||' | grep -vx plan | sort | uniq -c | tr -s ' ' | tr '\n' ';'; }
check() {  # check WHAT EXPECTED
  got=$(would_run)
  echo "$1: $got"
  [ "$got" = "$2" ] || { echo "FAIL: $1: expected '$2'"; exit 1; }
}
check "nothing changed" ""
sed -i 's/nu_max: 0.49/nu_max: 0.45/' "$dir/ci.yaml"
check "elastic_fit.nu_max" " 2 elastic-fit;"
mk figures -j2 > /dev/null 2>&1
sed -i 's/window_over_mean_diameter: 7.5/window_over_mean_diameter: 7.0/' "$dir/ci.yaml"
check "coarse_grain.window" " 4 coarse-grain; 2 elastic-fit;"
mk figures -j2 > /dev/null 2>&1
touch "$dir/build/bin/overload"
check "rebuilt overload" " 4 coarse-grain; 2 elastic-fit; 8 overload;"
mk figures -j2 > /dev/null 2>&1
sed -i 's/  mu: 0.5/  mu: 0.4/' "$dir/ci.yaml"
check "contact.mu" " 4 coarse-grain; 2 elastic-fit; 4 equilibrate; 8 overload; 4 prepare;"
mk figures -j2 > /dev/null 2>&1 || { echo "FAIL: the run with mu = 0.4"; exit 1; }
# Damage one byte of a response's bottom forces: the next stage reading it (coarse-grain or
# the figure-7 table) stops with exit 2, and make stops.
f="$dir/runs/ci/rain-like/s01/response-0deg.h5"
offset=$(h5ls -va "$f/response/delta_fy" 2>/dev/null | awk '/Address:/{print $2; exit}')
printf '\x42' | dd of="$f" bs=1 seek=$((offset + 16)) conv=notrunc status=none
set +e; out=$(mk figures 2>&1); code=$?; set -e
echo "$out" | grep -E "error" | head -3
[ "$code" != 0 ] || { echo "FAIL: make succeeded on a corrupted artifact"; exit 1; }
grep -qE "(coarse-grain|response-summary): error: .*response-0deg.h5: dataset 'response/delta_fy': corrupted dataset" <<<"$out" \
  || { echo "FAIL: no corrupted-dataset message from the next stage"; exit 1; }
grep -qE "Error 2" <<<"$out" || { echo "FAIL: the stage did not exit 2"; exit 1; }
echo ok
