#!/usr/bin/env bash
# A stage killed with SIGKILL midway leaves nothing that make later takes as done: the
# next make reruns it. usage: sigkill_leaves_nothing.sh SOURCE_DIR BUILD_DIR
set -u
src=$1 build=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
mkdir -p "$dir/workflows"
cp "$src/tests/data/workflows/slow-gg.yaml" "$dir/workflows/slowgg.yaml"
cp -r "$src/Makefile.pipeline" "$src/scripts" "$dir/"
cd "$dir"
mk() { make -f Makefile.pipeline --no-print-directory WORKFLOW=slowgg SKIP_BUILD=1 BUILD="$build" "$@"; }
mk packings > make.log 2>&1 &
target=runs/slowgg/grain-by-grain/s01/deposit.h5
for _ in $(seq 100); do pgrep -f "bin/prepare .*$target" >/dev/null && break; sleep 0.1; done
sleep 1
pkill -KILL -f "bin/prepare .*$target" || { echo "FAIL: prepare was not running"; cat make.log; exit 1; }
wait
[ ! -e "$target" ] || { echo "FAIL: a killed prepare left $target"; exit 1; }
mk -n packings 2>&1 | grep -q "bin/prepare .*$target" || { echo "FAIL: make would not rerun the killed stage"; exit 1; }
echo ok
