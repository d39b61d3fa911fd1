#!/usr/bin/env bash
# Side by side: the "Paper vs measured" table of two runs' report.md (e.g. the fast model
# against the exact procedure), with each difference in units of the combined error
# sqrt(e_a^2 + e_b^2). The error of a row is its calibrated standard error over samples
# (docs/error-calibration.md); a row without one in either report (a rejected model, fewer
# than 4 samples) is shown "(no error)" and has no distance.
# usage: scripts/compare-reports.sh REPORT_A REPORT_B   (markdown on stdout; exit 2 on bad input)
set -euo pipefail
[ $# = 2 ] || { echo "usage: $0 REPORT_A REPORT_B" >&2; exit 2; }
for f in "$1" "$2"; do
  grep -q '^## Paper vs measured' "$f" 2>/dev/null || { echo "$0: $f: no 'Paper vs measured' table (not a report.md?)" >&2; exit 2; }
done
table() {  # quantity|preparation|value|error, one line per row of the table
  awk -F' [|] ' '/^## Paper vs measured/ {on = 1; next} /^## / {on = 0}
    on && /^\| / && !/^\| quantity/ && !/^\|---/ {
      q = substr($1, 3); p = $2; m = $4; sub(/ \|$/, "", m)
      n = split(m, part, / \+- /); v = part[1] + 0; e = n > 1 ? part[n] : "0"; sub(/[ ,(].*/, "", e)
      print q "|" p "|" v "|" (e + 0) }' "$1"
}
echo "| quantity | preparation | A | B | B - A | combined error | (B - A) / error |"
echo "|---|---|---|---|---|---|---|"
join -t'#' <(table "$1" | sed 's/|/#/' | sed 's/|/#/' | awk -F'#' '{print $1 "@" $2 "#" $3}' | sort) \
           <(table "$2" | sed 's/|/#/' | sed 's/|/#/' | awk -F'#' '{print $1 "@" $2 "#" $3}' | sort) |
  awk -F'#' '{ split($2, a, "|"); split($3, b, "|"); split($1, k, "@")
    d = b[1] - a[1]; e = (a[2] > 0 && b[2] > 0) ? sqrt(a[2] * a[2] + b[2] * b[2]) : 0
    printf "| %s | %s | %s | %s | %+.4g | %s | %s |\n", k[1], k[2], shown(a[1], a[2]), shown(b[1], b[2]), d,
           (e > 0 ? sprintf("%.2g", e) : "-"), (e > 0 ? sprintf("%+.1f", d / e) : "-") }
    # A row without an error (a rejected model, fewer than 4 samples) is printed without one.
    function shown(v, err) { return err > 0 ? sprintf("%.4g +- %.2g", v, err) : sprintf("%.4g (no error)", v) }'
