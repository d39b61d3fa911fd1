#!/usr/bin/env bash
# The error of a WORKFLOW= that names no file: the workflows there are, and the nearest
# name (edit distance) when one is close. Exits 2.
# usage: no-workflow.sh NAME FILE
set -u
name=$1 file=$2
have=$(ls workflows/*.yaml 2>/dev/null | sed 's|^workflows/||; s|\.yaml$||' | tr '\n' ' ')
best=$(for w in $have; do
  awk -v a="$name" -v b="$w" 'BEGIN {
    n = length(a); m = length(b)
    for (i = 0; i <= n; i++) d[i, 0] = i
    for (j = 0; j <= m; j++) d[0, j] = j
    for (i = 1; i <= n; i++) for (j = 1; j <= m; j++) {
      c = d[i-1, j] + 1; if (d[i, j-1] + 1 < c) c = d[i, j-1] + 1
      s = d[i-1, j-1] + (substr(a, i, 1) != substr(b, j, 1)); if (s < c) c = s
      d[i, j] = c }
    print d[n, m], b }'
done | sort -n | head -1)
hint=""
# Close: at most a third of the name's letters wrong.
if [ -n "$best" ] && [ "${best%% *}" -le $(( (${#name} + 2) / 3 )) ]; then hint="; did you mean WORKFLOW=${best#* }?"; fi
echo "no workflow file '$file'$hint (workflows: ${have% })" >&2
exit 2
