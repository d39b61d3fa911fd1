# Profiles of the load-angle sweep (make angles): one preparation, one panel per angle of
# dirs (direction tags), h sigma_zz / F0 (black circles) and h sigma_xz / F0 (grey squares)
# with error bars, isotropic (solid blue) and orthotropic (dashed red) elasticity fitted to
# every direction of the sweep at once.
# usage (from the repository root): gnuplot -e "dir='runs/W/angles'; prep='rain-like'; dirs='m60deg m30deg 30deg 60deg'" scripts/plot-angle-profiles.gp
if (!exists("prep")) prep = "rain-like"
if (!exists("out")) out = dir."/angle-profiles-".prep
if (!exists("dirs")) dirs = "m60deg m30deg 30deg 60deg"
load "scripts/plot-directions.gp"
set xrange [-2:2]
set xlabel "x / h"
set ylabel "h {/Symbol s} / F_0"
set grid lc rgb "#e0e0e0"
set key outside bottom center horizontal Left reverse samplen 1.5 font ",11"
set xzeroaxis lt 1 lc rgb "#a0a0a0"
do for [fmt in "svg png"] {
  if (fmt eq "svg") { set terminal svg size panels_width,480 font "Helvetica,14" background rgb "white" }
  else { set terminal pngcairo size panels_width,480 font "Helvetica,12" }
  set output out.".".fmt
  set multiplot layout 1,panels title prep
  do for [d in dirs] {
    set title direction_title(d)
    data = dir."/".prep."-".d.".dat"
    fit = dir."/".prep."-fit-".d.".dat"
    plot data using 1:2:3 with yerrorbars pt 7 ps 0.5 lc rgb "black" title "{/Symbol s}_{zz}", \
         data using 1:4:5 with yerrorbars pt 5 ps 0.5 lc rgb "#909090" title "{/Symbol s}_{xz}", \
         fit using 1:2 with lines lw 2 lc rgb "#2050c0" title "isotropic", \
         fit using 1:3 with lines lw 2 lc rgb "#2050c0" notitle, \
         fit using 1:4 with lines lw 1.5 dt 2 lc rgb "#c03020" title "orthotropic", \
         fit using 1:5 with lines lw 1.5 dt 2 lc rgb "#c03020" notitle
  }
  unset multiplot
}
