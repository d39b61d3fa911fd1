#!/usr/bin/env bash
# The docs' numbers come from runs (docs/error-calibration.md, "Numbers in the docs"):
# 1. every docs/generated/report-<workflow>.md is that workflow's report.md as its goldens
#    pin it (the line ./report.md of golden/<workflow>/FILES_SHA256);
# 2. in every docs/*.md, each passage between
#      <!-- numbers from docs/generated/report-<workflow>.md -->  and  <!-- end numbers -->
#    quotes only numbers (digits with a decimal point) that the named report prints.
# usage: numbers_from_runs.sh SOURCE_DIR
set -euo pipefail
cd "$1"
fail=0
shopt -s nullglob
for f in docs/generated/report-*.md; do
  w=${f#docs/generated/report-}; w=${w%.md}
  want=$(awk '$2 == "./report.md" {print $1}' "golden/$w/FILES_SHA256" 2>/dev/null || true)
  have=$(sha256sum "$f" | cut -c1-64)
  if [ -z "$want" ]; then echo "$f: golden/$w/FILES_SHA256 pins no ./report.md" >&2; fail=1
  elif [ "$want" != "$have" ]; then echo "$f: sha256 $have, golden/$w pins $want (copy runs/$w/report.md after a bless)" >&2; fail=1
  fi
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
[ $fail = 0 ] && echo "numbers_from_runs: $checked numbers checked, every generated report pinned"
exit $fail
