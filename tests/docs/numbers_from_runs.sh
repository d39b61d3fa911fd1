#!/usr/bin/env bash
# The docs' numbers come from runs (docs/error-calibration.md, "Numbers in the docs"):
# 1. every file docs/generated/<workflow>/<name> that golden/<workflow>/FILES_SHA256 lists
#    (as ./<name>) has the bytes it pins: it is that run's own output; the others there
#    (benchmark outputs such as error-calibration.md) are dated measurements, not pinned;
# 2. in every docs/*.md, each passage between
#      <!-- numbers from docs/generated/<workflow>/<name> ... -->  and  <!-- end numbers -->
#    quotes only numbers (digits with a decimal point) that one of the named files prints;
#    a file docs/generated/<A>/compared-with-<B>.md is what scripts/compare-reports.sh
#    prints for the two generated reports (checked here);
# 3. each passage between
#      <!-- output of scripts/compare-reports.sh A B -->  and  <!-- end output -->
#    is exactly what that command prints (A and B: generated reports of step 1);
# 4. in the result docs (docs/results-*.md, docs/angles.md, docs/fast-model.md) every
#    number with a decimal point outside code blocks is in a passage of step 2 or 3, or in
#    a dated record of a run that is not kept, between
#      <!-- measured YYYY-MM-DD, program VERSION ... -->  and  <!-- end measured -->
#    (VERSION: the program version of the run, 7 to 12 hexadecimal digits).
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
for f in docs/generated/*/compared-with-*.md; do
  rest=${f#docs/generated/}; a=${rest%%/*}; b=${rest#*/compared-with-}; b=${b%.md}
  if [ "$(cat "$f")" != "$(bash scripts/compare-reports.sh "docs/generated/$a/report.md" "docs/generated/$b/report.md")" ]; then
    echo "$f: not what scripts/compare-reports.sh docs/generated/$a/report.md docs/generated/$b/report.md prints" >&2; fail=1
  else pinned=$((pinned + 1)); fi
done
checked=0
for doc in docs/*.md; do
  source="" line_no=0
  while IFS= read -r line; do
    line_no=$((line_no + 1))
    if [[ $line =~ \<!--\ numbers\ from\ (.+)\ --\> ]]; then source=${BASH_REMATCH[1]}; continue; fi
    if [[ $line == *"<!-- end numbers -->"* ]]; then source=""; continue; fi
    [ -n "$source" ] || continue
    read -ra files <<< "$source"
    for s in "${files[@]}"; do [ -f "$s" ] || { echo "$doc:$line_no: no file $s" >&2; fail=1; }; done
    for n in $(grep -oE '[0-9]+\.[0-9]+' <<< "$line" || true); do
      checked=$((checked + 1))
      grep -qF -- "$n" "${files[@]}" 2>/dev/null || { echo "$doc:$line_no: $n is not printed by $source" >&2; fail=1; }
    done
  done < "$doc"
done
outputs=0
for doc in docs/*.md; do
  while IFS=: read -r start command; do
    read -ra words <<< "$command"
    [ "${words[0]}" = scripts/compare-reports.sh ] && [ ${#words[@]} = 3 ] ||
      { echo "$doc:$start: not a compare-reports.sh command: $command" >&2; fail=1; continue; }
    quoted=$(awk -v s="$start" 'NR > s && /<!-- end output -->/ {exit} NR > s' "$doc")
    if [ "$quoted" != "$(bash "${words[@]}")" ]; then
      echo "$doc:$start: the passage is not what '$command' prints now (paste its output)" >&2; fail=1
    else outputs=$((outputs + 1)); fi
  done < <(grep -n -o '<!-- output of .* -->' "$doc" | sed -E 's/<!-- output of (.*) -->/\1/')
done
measured=0
for doc in docs/results-*.md docs/angles.md docs/fast-model.md; do
  # awk prints one line per offence and, last, "measured N".
  out=$(awk -v doc="$doc" '
    /^```/ { code = !code; next }
    code { next }
    /<!-- (numbers from|output of) / { state = "run"; next }
    /<!-- measured / {
      if ($0 !~ /<!-- measured [0-9][0-9][0-9][0-9]-[0-9][0-9]-[0-9][0-9], program [0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f][0-9a-f]*[^0-9a-f]/)
        print doc ":" NR ": a measured block names its date and program version: <!-- measured YYYY-MM-DD, program VERSION ... -->"
      state = "measured"; next
    }
    /<!-- end (numbers|output|measured) -->/ { state = ""; next }
    {
      line = $0; n = 0
      while (match(line, /[0-9]+\.[0-9]+/)) { n++; line = substr(line, RSTART + RLENGTH) }
      if (n == 0) next
      if (state == "measured") measured += n
      else if (state != "run") print doc ":" NR ": " n " number(s) neither from a run nor in a measured block: " $0
    }
    END { print "measured " measured + 0 }' "$doc")
  bad=$(grep -v '^measured ' <<< "$out" || true)
  [ -z "$bad" ] || { echo "$bad" >&2; fail=1; }
  measured=$((measured + $(sed -n 's/^measured //p' <<< "$out")))
done
[ $fail = 0 ] && echo "numbers_from_runs: $pinned generated files as their goldens pin them, $checked numbers checked, $outputs command outputs as quoted, $measured numbers in dated records"
exit $fail
