#!/usr/bin/env bash
# The size series (docs/results-response.md, "Size"): the GG / RL ratios of runs of one
# model at several N side by side against d / h, at a fixed window in mean diameters (each
# run's own report) and at a fixed window in layer thicknesses (the window-series report of
# each run at the window given), and per column the straight line ratio = r_inf + b d / h
# fitted by weighted least squares (weights 1 / error^2: the runs share no sample), with
# r_inf's verdict against the paper's 1.1 and 1 (docs/error-calibration.md, "Verdicts"; not
# judged when a point of the column rests on a rejected orthotropic fit),
# whether b is told apart from 0, and the line's chi2 (points - 2 degrees of freedom).
# Reads only: it refuses (exit 2) a run without its report or window-series report, and a
# series of fewer than two layer thicknesses.
# usage: size-series.sh RUNS "W:L W:L ..."   (W a workflow, L the ell / d of its fixed-ell/h report)
set -euo pipefail
runs=$1 series=$2
source "$(dirname "$0")/report-cells.sh"
rows_d="" rows_h="" points=""
for item in $series; do
  w=${item%%:*} ell=${item#*:}
  own="$runs/$w/report.md" scaled="$runs/windows-$w/ell-$ell/$w/report.md"
  for f in "$own" "$scaled"; do
    [ -f "$f" ] || { echo "size-series: $f is missing (make report and make window-series WORKFLOW=$w WINDOWS=\"... $ell\")" >&2; exit 2; }
  done
  yaml="workflows/$w.yaml"
  [ -f "$yaml" ] || { echo "size-series: no $yaml" >&2; exit 2; }
  n=$(awk '/^grains:/ {g = 1} g && /^  count:/ {print $2; exit}' "$yaml")
  d=$(awk '/^grains:/ {g = 1} g && /^  r_min:/ {r = $2} g && /^  r_max_over_r_min:/ {q = $2} END {print r * (1 + q)}' "$yaml")
  h=$(awk -F' [|] ' '$1 == "| rain-like" {split($7, v, " "); print v[1]; exit}' "$runs/$w/packings.md")
  [ -n "$h" ] || { echo "size-series: no rain-like h in $runs/$w/packings.md" >&2; exit 2; }
  hd=$(awk -v h="$h" -v d="$d" 'BEGIN {printf "%.1f", h / d}')
  dh=$(awk -v h="$h" -v d="$d" 'BEGIN {printf "%.4f", d / h}')
  cells() {  # the four ratio cells of a report
    local r=$1
    echo "$(report_ratio "$r" "0 deg" raw) | $(report_ratio "$r" "0 deg" maximum) | $(report_ratio "$r" "45 deg" raw) | $(report_ratio "$r" "45 deg" maximum)"
  }
  own_cells=$(cells "$own") scaled_cells=$(cells "$scaled")
  own_ell=$(awk '/^coarse_grain:/ {c = 1} c && /window_over_mean_diameter:/ {print $2; exit}' "$yaml")
  rows_d+="| $n | $hd | $dh | $own_ell | $own_cells |"$'\n'
  rows_h+="| $n | $hd | $dh | $ell | $scaled_cells |"$'\n'
  points+="d $dh | $own_cells"$'\n'"h $dh | $scaled_cells"$'\n'
done
sizes=$(grep -o '^d [0-9.]*' <<< "$points" | sort -u | wc -l)
[ "$sizes" -ge 2 ] || { echo "size-series: \"$series\" has $sizes layer thickness, a line needs at least 2" >&2; exit 2; }
# The weighted straight line per table and column, from "value +- error (verdict)" cells.
fit() {  # $1: d or h
  awk -F' [|] ' -v t="$1" '
    $1 ~ "^" t " " {
      x = substr($1, 3) + 0
      for (c = 2; c <= 5; ++c) {
        split($c, w, " ")
        if ($c ~ /fit rejected/) rejected[c] = 1
        n[c]++; S[c] += 1 / w[3]^2; Sx[c] += x / w[3]^2; Sy[c] += w[1] / w[3]^2
        Sxx[c] += x * x / w[3]^2; Sxy[c] += x * w[1] / w[3]^2; Y[c, n[c]] = w[1]; X[c, n[c]] = x; E[c, n[c]] = w[3]
      }
    }
    END {
      name[2] = "0 deg, raw maximum"; name[3] = "0 deg, orthotropic curve"; name[4] = "45 deg, raw maximum"; name[5] = "45 deg, orthotropic curve"
      for (c = 2; c <= 5; ++c) {
        D = S[c] * Sxx[c] - Sx[c]^2
        a = (Sxx[c] * Sy[c] - Sx[c] * Sxy[c]) / D; b = (S[c] * Sxy[c] - Sx[c] * Sy[c]) / D
        ea = sqrt(Sxx[c] / D); eb = sqrt(S[c] / D)
        chi2 = 0; for (k = 1; k <= n[c]; ++k) chi2 += ((Y[c, k] - a - b * X[c, k]) / E[c, k])^2
        to11 = (a - 1.1) / ea; to1 = (a - 1) / ea
        r11 = sprintf("%.1f", to11) + 0; r1 = sprintf("%.1f", to1) + 0
        v = (r11 < -2 || r11 > 2) ? "disagrees" : ((r1 < -2 || r1 > 2) ? "agrees" : "undecided")
        if (rejected[c]) v = "not judged: an orthotropic fit of the series is rejected"
        rb = sprintf("%.1f", b / eb) + 0
        printf "| %s | %.3f +- %.3f (%s; %+.1f errors from 1.1, %+.1f from 1) | %+.2f +- %.2f (%s) | %.2f (%d) |\n", name[c], a, ea, v, r11, r1, b, eb,
          (rb < -2 || rb > 2) ? sprintf("told apart from 0, %+.1f errors", rb) : sprintf("within 2 errors of 0, %+.1f", rb), chi2, n[c] - 2
      }
    }' <<< "$points"
}
header="| N | h / d | d / h | ell / d | 0 deg, raw maximum | 0 deg, orthotropic curve | 45 deg, raw maximum | 45 deg, orthotropic curve |"
fit_header="| estimator | r_inf (d / h -> 0) | slope b | chi2 (dof) |"
cat <<EOF
# The size series: $(for item in $series; do printf '`%s` ' "${item%%:*}"; done)

The GG / RL ratios as each report states them (calibrated errors and verdicts: agrees = 1.1 and not 1,
undecided = both, disagrees = not 1.1; fit rejected = an orthotropic fit the ratio rests on is rejected), h the
mean rain-like layer thickness and d the mean diameter. Each column is fitted by the straight line ratio = r_inf +
b d / h, weighted by 1 / error^2 (the runs share no sample); r_inf is judged as a ratio is, b is told apart from 0
beyond 2 errors.

## At a fixed window in mean diameters (each run's own report)

$header
|---|---|---|---|---|---|---|---|
${rows_d}
$fit_header
|---|---|---|---|
$(fit d)

## At a fixed window in layer thicknesses (the window-series reports)

$header
|---|---|---|---|---|---|---|---|
${rows_h}
$fit_header
|---|---|---|---|
$(fit h)
EOF
