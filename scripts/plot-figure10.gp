# Figures 10 and 11 of Atman et al. 2005: the bottom stress response of one preparation
# (points with error bars: h sigma_zz / F0 black circles, h sigma_xz / F0 grey squares)
# and isotropic elasticity at the fitted nu (solid: joint fit of both directions; dashed,
# vertical panel: fit of the vertical load alone), nu in the legend below the panels.
# One panel per load direction (dirs, the workflow's direction tags; the paper's: vertical
# on the left, 45 degrees on the right).
# usage: gnuplot -e "dir='runs/W/fits'; prep='rain-like'; out='runs/W/figure10'; dirs='0deg 45deg'" scripts/plot-figure10.gp
if (!exists("prep")) prep = "rain-like"
if (!exists("out")) out = dir."/figure10"
if (!exists("dirs")) dirs = "0deg 45deg"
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
    stats fit using 6 nooutput
    nu_joint = STATS_min
    if (d eq "0deg") { stats fit using 7 nooutput; nu_vertical = STATS_min }
    if (d eq "0deg") {
      plot data using 1:2:3 with yerrorbars pt 7 ps 0.5 lc rgb "black" title "{/Symbol s}_{zz}", \
           data using 1:4:5 with yerrorbars pt 5 ps 0.5 lc rgb "#909090" title "{/Symbol s}_{xz}", \
           fit using 1:2 with lines lw 2 lc rgb "#2050c0" title sprintf("elasticity, joint fit, {/Symbol n} = %.3f", nu_joint), \
           fit using 1:3 with lines lw 2 lc rgb "#2050c0" notitle, \
           fit using 1:4 with lines lw 1.5 dt 2 lc rgb "#c03020" title sprintf("vertical-only fit, {/Symbol n} = %.3f", nu_vertical), \
           fit using 1:5 with lines lw 1.5 dt 2 lc rgb "#c03020" notitle
    } else {
      plot data using 1:2:3 with yerrorbars pt 7 ps 0.5 lc rgb "black" title "{/Symbol s}_{zz}", \
           data using 1:4:5 with yerrorbars pt 5 ps 0.5 lc rgb "#909090" title "{/Symbol s}_{xz}", \
           fit using 1:2 with lines lw 2 lc rgb "#2050c0" title sprintf("elasticity, joint fit, {/Symbol n} = %.3f", nu_joint), \
           fit using 1:3 with lines lw 2 lc rgb "#2050c0" notitle
    }
  }
  unset multiplot
}
