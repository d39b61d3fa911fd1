#!/usr/bin/env bash
# Draws one figure with gnuplot so that nothing half-written ever has the figure's name:
# gnuplot writes OUT.partial.svg and OUT.partial.png, both must be complete (the SVG closed
# by </svg>, the PNG ending in its IEND chunk: a full disk or a killed gnuplot leaves them
# cut short, and gnuplot may still exit 0), then both are renamed to OUT.png and OUT.svg,
# the SVG last (make's target is the SVG).
# usage: scripts/plot.sh OUT SCRIPT.gp "gnuplot -e settings, without out"
set -u
out=$1 script=$2 settings=$3
partial=$out.partial
rm -f "$partial.svg" "$partial.png"
fail() { echo "plot: $out: $1" >&2; rm -f "$partial.svg" "$partial.png"; exit 1; }
gnuplot -e "$settings; out='$partial'" "$script" || fail "gnuplot failed"
tail -c 64 "$partial.svg" 2> /dev/null | grep -q '</svg>' || fail "the SVG is incomplete (disk full?)"
[ -s "$partial.png" ] || fail "no PNG"
tail -c 12 "$partial.png" 2> /dev/null | grep -q 'IEND' || fail "the PNG is incomplete (disk full?)"
mv "$partial.png" "$out.png" && mv "$partial.svg" "$out.svg" || fail "cannot rename"
