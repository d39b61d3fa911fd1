# Figures 8 and 9 of Atman et al. 2005: the bottom stress response h sigma/F0 against x/h,
# rain-like (black) and grain-by-grain (grey) on the same axes, one panel per load direction
# (the paper's: vertical on the left, 45 degrees on the right), error bars = standard error
# over samples. col = 2 for sigma_zz (figure 8), 4 for sigma_xz (figure 9); dirs = the
# workflow's direction tags (runs/W/plan.mk's PLAN_DIRECTIONS).
# usage: gnuplot -e "dir='runs/W/profiles'; out='runs/W/figure9'; col=4; dirs='0deg 45deg'" scripts/plot-figure9.gp
if (!exists("dir")) dir = "."
if (!exists("col")) col = 4
if (!exists("out")) out = dir."/figure9"
if (!exists("dirs")) dirs = "0deg 45deg"
load "scripts/plot-directions.gp"
name = (col == 2) ? "{/Symbol s}_{zz}" : "{/Symbol s}_{xz}"
set xrange [-2:2]
set xlabel "x / h"
set ylabel "h ".name." / F_0"
set grid lc rgb "#e0e0e0"
set key top left Left reverse samplen 1.5 font ",11"
set xzeroaxis lt 1 lc rgb "#a0a0a0"
set style line 1 lc rgb "black" pt 7 ps 0.6 lw 1.5
set style line 2 lc rgb "#a0a0a0" pt 5 ps 0.6 lw 1.5
do for [fmt in "svg png"] {
  if (fmt eq "svg") { set terminal svg size panels_width,420 font "Helvetica,14" background rgb "white" }
  else { set terminal pngcairo size panels_width,420 font "Helvetica,12" }
  set output out.".".fmt
  set multiplot layout 1,panels
  do for [d in dirs] {
    set title direction_title(d)
    plot dir."/rain-like-".d.".dat" using 1:col:col+1 with yerrorlines ls 1 title "rain-like", \
         dir."/grain-by-grain-".d.".dat" using 1:col:col+1 with yerrorlines ls 2 title "grain-by-grain"
  }
  unset multiplot
}
