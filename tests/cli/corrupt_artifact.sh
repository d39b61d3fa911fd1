#!/usr/bin/env bash
# A byte flipped inside a dataset: artifact-check exits 2 naming the file and dataset.
# usage: corrupt_artifact.sh WRITE_TEST_ARTIFACT ARTIFACT_CHECK
set -eu
writer=$1 check=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
offset=$("$writer" "$dir/a.h5")   # prints the file offset of dataset 'state/x'
"$check" --in "$dir/a.h5" >/dev/null
cp "$dir/a.h5" "$dir/b.h5"
printf '\x55' | dd of="$dir/b.h5" bs=1 seek=$((offset + 100)) conv=notrunc status=none
set +e
out=$("$check" --in "$dir/a.h5" "$dir/b.h5" 2>&1)
code=$?
set -e
echo "$out"
[ "$code" = 2 ] || { echo "FAIL: exit code $code, expected 2"; exit 1; }
grep -q "$dir/b.h5: dataset 'state/x': corrupted dataset" <<<"$out" || { echo "FAIL: message"; exit 1; }
echo ok
