#!/usr/bin/env bash
# check-golden fails when a listed file is missing from the rerun, or differs.
# usage: golden_detects_changes.sh SOURCE_DIR BUILD_DIR
set -u
src=$1 build=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$src"
check() { make -f Makefile.pipeline --no-print-directory check-golden WORKFLOW=ci SKIP_BUILD=1 BUILD="$build" GOLDEN="$1" -j2 > "$dir/log" 2>&1; }
cp golden/ci/SHA256SUMS "$dir/extra"
echo "0000000000000000000000000000000000000000000000000000000000000000  ./rain-like/s09/packing.h5" >> "$dir/extra"
check "$dir/extra" && { echo "FAIL: a listed file that the run does not make passed"; exit 1; }
grep -q "s09/packing.h5" "$dir/log" || { cat "$dir/log"; echo "FAIL: the missing file is not named"; exit 1; }
awk 'NR == 1 { c = substr($0, 1, 1); $0 = (c == "0" ? "1" : "0") substr($0, 2) } { print }' \
  golden/ci/SHA256SUMS > "$dir/changed"
cmp -s "$dir/changed" golden/ci/SHA256SUMS && { echo "FAIL: could not alter the list"; exit 1; }
check "$dir/changed" && { echo "FAIL: a changed checksum passed"; exit 1; }
echo ok
