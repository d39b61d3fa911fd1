#!/usr/bin/env bash
# make help prints scripts/help.txt: every target it names is one of Makefile.pipeline's,
# every target one types is in it, and every cost it quotes is in the file it cites.
# usage: make_help.sh SOURCE_DIR
set -u
cd "$1"
fail=0
out=$(make -f Makefile.pipeline --no-print-directory help WORKFLOW=ci) || { echo "FAIL: make help: exit $?"; exit 1; }
grep -qF "$(head -1 scripts/help.txt)" <<<"$out" && grep -q "(now WORKFLOW=ci)" <<<"$out" || { echo "FAIL: make help does not print scripts/help.txt"; exit 1; }
# The table's rows: from the dashed line to the first empty line.
table=$(awk '/^-+[+]/ {on = 1; next} on && !NF {exit} on' scripts/help.txt)
# Their targets ("figure6 ... 11" is figure6 to figure11).
rows=$(awk -F' *[|] *' '{print $1}' <<<"$table" |
  sed 's/^figure6 \.\.\. 11$/figure6 figure7 figure8 figure9 figure10 figure11/')
known=$(make -f Makefile.pipeline -pRrq WORKFLOW=ci SKIP_BUILD=1 : 2>/dev/null | grep -oE '^[a-z0-9-]+:' | tr -d : | sort -u)
for t in $rows; do
  grep -qx "$t" <<<"$known" || { echo "FAIL: help names '$t', not a target of Makefile.pipeline"; fail=1; }
done
# The targets one types: the .PHONY ones but the DAG's inner ones and helpers of others.
internal="fuzz-build methods-packings build-all deps-test sanitize-fast status-targets"
for t in $(grep -hE '^\.PHONY:' Makefile.pipeline | sed 's/^\.PHONY://' | tr ' ' '\n' | grep -vE '^(\$|dag-|$)'); do
  case " $internal " in *" $t "*) continue ;; esac
  grep -qE "(^| |\()$t( |:|,|\))" scripts/help.txt || { echo "FAIL: target '$t' is not in scripts/help.txt"; fail=1; }
done
# Every cost is "-", "runs nothing" or "context: quote [file]" with the quote word for word
# in the file (line breaks read as spaces).
while IFS= read -r c; do
  case $c in - | "runs nothing") continue ;; esac
  if ! [[ $c =~ ^[^:]+:\ (.+)\ \[([^]]+)\]$ ]]; then echo "FAIL: cost '$c': not 'context: quote [file]'"; fail=1; continue; fi
  quote=${BASH_REMATCH[1]} file=${BASH_REMATCH[2]}
  if [ ! -f "$file" ]; then echo "FAIL: cost '$c': no file $file"; fail=1; continue; fi
  tr '\n' ' ' < "$file" | tr -s ' ' | grep -qF -- "$quote" || { echo "FAIL: cost '$c': '$quote' is not in $file"; fail=1; continue; }
  echo "cost '$quote' is in $file"
done < <(awk -F' *[|] *' '{print $3}' <<<"$table" | sed 's/; /\n/g')
[ "$fail" = 0 ] && echo ok
exit "$fail"
