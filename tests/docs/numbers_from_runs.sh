#!/usr/bin/env bash
# The docs' numbers come from runs (docs/error-calibration.md, "Numbers in the docs"):
# 1. every file docs/generated/<workflow>/<name> that golden/<workflow>/FILES_SHA256 lists
#    (as ./<name>) has the bytes it pins: it is that run's own output; the others there
#    (benchmark outputs such as error-calibration.md) are dated measurements, not pinned;
# 2. in every docs/*.md, each passage between
#      <!-- numbers from docs/generated/<workflow>/<name> -->  and  <!-- end numbers -->
#    quotes only numbers (digits with a decimal point) that the named file prints.
# usage: numbers_from_runs.sh SOURCE_DIR
set -euo pipefail
cd "$1"
fail=0
shopt -s nullglob
pinned=0
for f in docs/generated/*/*; do
  rest=${f#docs/generated/}; w=${rest%%/*}; name=${rest#*/}
  [ -f "golden/$w/FILES_SHA256" ] || { echo "$f: no golden/$w/FILES_SHA256" >&2; fail=1; continue; }
  want=$(awk -v n="./$name" '$2 == n {print $1}' "golden/$w/FILES_SHA256")
  [ -n "$want" ] || continue
  have=$(sha256sum "$f" | cut -c1-64)
  if [ "$want" != "$have" ]; then echo "$f: sha256 $have, golden/$w pins $want (copy runs/$w/$name after a bless)" >&2; fail=1
  else pinned=$((pinned + 1)); fi
done
checked=0
for doc in docs/*.md; do
  source="" line_no=0
  while IFS= read -r line; do
    line_no=$((line_no + 1))
    if [[ $line =~ \<!--\ numbers\ from\ ([^ ]+)\ --\> ]]; then source=${BASH_REMATCH[1]}; continue; fi
    if [[ $line == *"<!-- end numbers -->"* ]]; then source=""; continue; fi
    [ -n "$source" ] || continue
    [ -f "$source" ] || { echo "$doc:$line_no: no file $source" >&2; fail=1; continue; }
    for n in $(grep -oE '[0-9]+\.[0-9]+' <<< "$line" || true); do
      checked=$((checked + 1))
      grep -qF -- "$n" "$source" || { echo "$doc:$line_no: $n is not printed by $source" >&2; fail=1; }
    done
  done < "$doc"
done
[ $fail = 0 ] && echo "numbers_from_runs: $pinned generated files as their goldens pin them, $checked numbers checked"
exit $fail
