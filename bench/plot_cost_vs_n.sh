#!/usr/bin/env bash
# Cost against N from the rows bench/model_cost.sh appends to DAT (model, preparation, N,
# prepare, equilibrate CPU s, peak MB, overload CPU s): per stage kind, model and preparation
# the least-squares exponent b of CPU ~ N^b over every measured N (printed, and in the
# legend), and a log-log figure OUT.svg / OUT.png with one panel per stage kind.
# usage: bench/plot_cost_vs_n.sh DAT OUT
set -euo pipefail
dat=$1 out=$2
[ -s "$dat" ] || { echo "plot_cost_vs_n: $dat: no rows (run DAT=$dat bench/model_cost.sh N ...)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# One series per (stage, model, preparation): "N cpu" lines in $tmp/<stage>-<model>-<prep>.dat
# (CPU below 0.05 s is below the timer's resolution: left out), and the fits in $tmp/fits.
awk -v dir="$tmp" '
  { col["prepare"] = 4; col["equilibrate"] = 5; col["overload"] = 7
    for (s in col) { c = $(col[s]); if (c + 0 < 0.05) continue
      f = dir "/" s "-" $1 "-" $2 ".dat"; print $3, c >> f
      k = s " " $1 " " $2; n[k]++; sx[k] += log($3); sy[k] += log(c); sxx[k] += log($3)^2; sxy[k] += log($3) * log(c) } }
  END { for (k in n) { b = (n[k] > 1) ? (n[k] * sxy[k] - sx[k] * sy[k]) / (n[k] * sxx[k] - sx[k]^2) : 0
          printf "%s %d %.2f\n", k, n[k], b > (dir "/fits") } }' "$dat"
sort -o "$tmp/fits" "$tmp/fits"
echo "# least-squares exponent b of CPU ~ N^b (stage, model, preparation, sizes, b):"
awk '$4 > 1 { printf "#   %-12s %-12s %-15s %d sizes: b = %s\n", $1, $2, $3, $4, $5 }' "$tmp/fits"
# gnuplot: one plot command per panel, a series per fit line.
{
  echo "set logscale xy; set grid lc rgb '#e0e0e0'; set key top left font ',10' samplen 2"
  echo "set xlabel 'N (grains)'; set ylabel 'CPU s (one sample)'; set xrange [500:100000]"
  for fmt in svg png; do
    if [ $fmt = svg ]; then echo "set terminal svg size 1500,480 font 'Helvetica,13' background rgb 'white'"
    else echo "set terminal pngcairo size 1500,480 font 'Helvetica,11'"; fi
    echo "set output '$out.partial.$fmt'"
    echo "set multiplot layout 1,3"
    for stage in prepare equilibrate overload; do
      case $stage in prepare) title="deposition (prepare)";; equilibrate) title="relaxation (equilibrate)";; overload) title="one response (overload)";; esac
      echo "set title '$title'"
      plot=""
      while read -r s model prep sizes b; do
        [ "$s" = "$stage" ] || continue
        [ "$stage$prep" != preparerain-like ] || continue  # placing the grains: no cost to speak of
        colour=$([ "$prep" = rain-like ] && echo "#1b4f9c" || echo "#d95f02")
        dash=$([ "$model" = paper ] && echo 1 || echo 2)
        point=$([ "$model" = paper ] && echo 7 || echo 4)
        label="$prep, $model"; [ "$sizes" -gt 1 ] && label="$label: b = $b"
        plot="$plot${plot:+, }'$tmp/$stage-$model-$prep.dat' using 1:2 with linespoints lc rgb '$colour' dt $dash pt $point ps 0.8 lw 1.5 title '$label'"
      done < "$tmp/fits"
      echo "plot $plot"
    done
    echo "unset multiplot"
  done
} > "$tmp/plot.gp"
gnuplot "$tmp/plot.gp"
mv "$out.partial.png" "$out.png" && mv "$out.partial.svg" "$out.svg"
echo "wrote $out.svg, $out.png"
