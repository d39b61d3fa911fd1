#!/usr/bin/env bash
# The candidate nearest to NAME by edit distance, if it is close (at most a third of the
# name's letters wrong); prints nothing otherwise. For the did-you-mean of bad names.
# usage: nearest-name.sh NAME CANDIDATE...
set -u
name=$1
shift
best=$(for w in "$@"; do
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
if [ -n "$best" ] && [ "${best%% *}" -le $(( (${#name} + 2) / 3 )) ]; then echo "${best#* }"; fi
