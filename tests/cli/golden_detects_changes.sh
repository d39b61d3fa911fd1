#!/usr/bin/env bash
# The golden check fails, and says where, when a run differs from the lists: a listed
# artifact missing, an artifact's contents changed (named with its differing datasets and
# how far they moved), a table's bytes changed, a file the lists do not pin; and with a
# reference run it prints the first differing value.
# usage: golden_detects_changes.sh SOURCE_DIR BUILD_DIR
set -u
source "$(dirname "$0")/ci_run_setup.sh" "$1" "$2"
check() { scripts/check-golden.sh "$run" "$1" "$build/bin/artifact-check" ${2:-} > "$dir/log" 2>&1; }
expect_fail() {  # LIST_DIR PATTERN WHAT [REFERENCE]
  if check "$1" "${4:-}"; then cat "$dir/log"; echo "FAIL: $3 passed"; exit 1; fi
  grep -Eq "$2" "$dir/log" || { cat "$dir/log"; echo "FAIL: $3: the report does not say '$2'"; exit 1; }
}
fresh() { rm -rf "$dir/g"; cp -r golden/ci "$dir/g"; }

fresh
check "$dir/g" || { cat "$dir/log"; echo "FAIL: the unaltered lists do not pass"; exit 1; }

fresh
echo "0000000000000000000000000000000000000000000000000000000000000000  ./rain-like/s09/packing.h5" >> "$dir/g/CONTENT_SHA256"
expect_fail "$dir/g" "s09/packing.h5: FAILED \(missing\)" "a listed artifact that the run does not make"

fresh
sed -i '\|  \./grain-by-grain/fit\.h5$|s/^./x/' "$dir/g/CONTENT_SHA256"
awk 'index($5, "grain-by-grain/fit.h5:scan/joint/nu") && !done { $1 = "0" substr($1, 2); $3 = $3 * 1.001; done = 1 } { print }' \
  golden/ci/DATASETS > "$dir/g/DATASETS"
expect_fail "$dir/g" "grain-by-grain/fit.h5: content differs" "a changed artifact content"
grep -Eq "grain-by-grain/fit.h5:scan/joint/nu \([0-9]+ values\): sum\|v\| .* \(relative 0\.00(1|099)\)" "$dir/log" \
  || { cat "$dir/log"; echo "FAIL: the differing dataset and its relative change are not named"; exit 1; }

fresh
awk 'NR == 1 { c = substr($0, 1, 1); $0 = (c == "0" ? "1" : "0") substr($0, 2) } { print }' golden/ci/FILES_SHA256 > "$dir/g/FILES_SHA256"
expect_fail "$dir/g" "FAILED" "a changed table or figure"

fresh
grep -v "packings.md" golden/ci/FILES_SHA256 > "$dir/g/FILES_SHA256"
expect_fail "$dir/g" "not in the golden lists: ./packings.md" "a file the lists do not pin"

# A reference run whose sample 1 is the run's sample 2: first differing values are printed.
fresh
sed -i 's|^[0-9a-f]*  ./rain-like/s01/packing.h5|0  ./rain-like/s01/packing.h5|' "$dir/g/CONTENT_SHA256"
cp -r "$run" "$dir/ref"
cp "$run/rain-like/s02/packing.h5" "$dir/ref/rain-like/s01/packing.h5"
expect_fail "$dir/g" "rain-like/s01/packing.h5:[^:]+: (first difference at index [0-9]+: .* vs .* ulps|other element type or count)" \
  "an artifact that differs from the reference run" "$dir/ref"
echo ok
