#!/usr/bin/env bash
# Compares a finished run of a workflow with its golden lists (golden/README.md):
#   FILES_SHA256    bytes of every file but the artifacts: tables, figures, parameter files, report
#   CONTENT_SHA256  content_sha256 of every artifact (everything but the program version stamps)
#   DATASETS        per dataset of every artifact: checksum, count, sum |v|, max |v|
# A content mismatch names the artifact, each dataset that differs and how far its sum |v|
# and max |v| moved: ~1e-16 relative is a last-bit difference (another CPU, another libm
# path), more is other numbers. With a reference run (a run made where the goldens pass),
# each differing dataset's first differing value is printed as well.
# usage: check-golden.sh RUN_DIR GOLDEN_DIR ARTIFACT_CHECK [REFERENCE_RUN_DIR]
# Exit 0 if everything matches, 1 otherwise.
set -u
run=$1 golden=$2 check=$3 reference=${4:-}
for f in FILES_SHA256 CONTENT_SHA256 DATASETS; do
  [ -f "$golden/$f" ] || { echo "check-golden: no $golden/$f" >&2; exit 2; }
done
[ -x "$check" ] || { echo "check-golden: no artifact-check at $check" >&2; exit 2; }
check=$(cd "$(dirname "$check")" && pwd)/$(basename "$check")
golden=$(cd "$golden" && pwd)
[ -z "$reference" ] || reference=$(cd "$reference" && pwd) || { echo "check-golden: no reference run $4" >&2; exit 2; }
cd "$run" || exit 2
made=$(mktemp) pinned=$(mktemp)
trap 'rm -f "$made" "$pinned"' EXIT
failed=0

# Bytes of the non-artifact files.
if ! out=$(sha256sum --quiet --strict -c "$golden/FILES_SHA256" 2>&1); then echo "$out"; failed=1; fi

# Every file the run made must be pinned by one of the lists.
find . -type f ! -name '*.tmp' ! -name '*.png' ! -path './logs/*' | LC_ALL=C sort > "$made"
awk '{print $2}' "$golden/FILES_SHA256" "$golden/CONTENT_SHA256" | LC_ALL=C sort > "$pinned"
LC_ALL=C comm -23 "$made" "$pinned" | sed 's/^/not in the golden lists: /' | grep . && failed=1

# Contents of the artifacts, and where they differ.
while read -r want file; do
  if [ ! -f "$file" ]; then echo "$file: FAILED (missing)"; failed=1; continue; fi
  got=$("$check" --in "$file" | awk '{print $NF}')
  [ "$got" = "$want" ] && continue
  failed=1
  echo "$file: content differs (content_sha256 $got, golden $want)"
  "$check" --datasets --in "$file" | awk -v f="${file#./}" -v list="$golden/DATASETS" '
    function rel(a, b) { d = a - b; if (d < 0) d = -d; m = (a < 0 ? -a : a); n = (b < 0 ? -b : b);
                         if (n > m) m = n; return m > 0 ? d / m : 0 }
    BEGIN { while ((getline line < list) > 0) { split(line, g, " "); sub(/^\.\//, "", g[5]);
              order[++n] = g[5]; sha[g[5]] = g[1]; cnt[g[5]] = g[2]; sum[g[5]] = g[3]; mx[g[5]] = g[4] } }
    { key = $5; sub(/^\.\//, "", key); seen[key] = 1
      if (!(key in sha)) { print "  " key ": not in the golden DATASETS"; next }
      if ($1 == sha[key]) next
      if ($2 != cnt[key]) { printf "  %s: %s values, golden %s\n", key, $2, cnt[key]; next }
      printf "  %s (%s values): sum|v| %s vs %s (relative %.2g), max|v| %s vs %s (relative %.2g)\n",
             key, $2, $3, sum[key], rel($3, sum[key]), $4, mx[key], rel($4, mx[key]) }
    END { for (i = 1; i <= n; ++i) if (index(order[i], f ":") == 1 && !(order[i] in seen)) print "  " order[i] ": missing" }'
  if [ -n "$reference" ] && [ -f "$reference/$file" ]; then
    "$check" --in "$file" --against "$reference/$file" | sed 's/^/  /'
  fi
done < "$golden/CONTENT_SHA256"
exit $failed
