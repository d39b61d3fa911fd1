#!/usr/bin/env bash
# Draws one figure with gnuplot so that nothing half-written ever has the figure's name:
# gnuplot writes OUT.partial.svg and OUT.partial.png, the SVG must be complete (closed by
# </svg>: a full disk or a killed gnuplot leaves it open, and gnuplot may still exit 0),
# then both are renamed to OUT.svg and OUT.png, the PNG last (make's target is the SVG).
# usage: scripts/plot.sh OUT SCRIPT.gp "gnuplot -e settings, without out"
set -u
out=$1 script=$2 settings=$3
partial=$out.partial
rm -f "$partial.svg" "$partial.png"
fail() { echo "plot: $out: $1" >&2; rm -f "$partial.svg" "$partial.png"; exit 1; }
gnuplot -e "$settings; out='$partial'" "$script" || fail "gnuplot failed"
tail -c 64 "$partial.svg" 2> /dev/null | grep -q '</svg>' || fail "the SVG is incomplete (disk full?)"
[ -s "$partial.png" ] || fail "no PNG"
mv "$partial.png" "$out.png" && mv "$partial.svg" "$out.svg" || fail "cannot rename"
