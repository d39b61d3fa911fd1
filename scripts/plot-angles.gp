# The load-angle sweep of one preparation (make angles): left, the heights h sigma / F0 of
# the sigma_zz maximum (black), the sigma_xz maximum (blue) and minimum (red) against the
# load angle theta; right, where they lie (x / h). Points: measured, error bars = standard
# error over samples; solid lines: isotropic elasticity, dashed: orthotropic, both fitted to
# every direction at once. Columns: angle-table's <prep>-peaks.dat.
# usage (from the repository root): gnuplot -e "dir='runs/W/angles'; prep='rain-like'; out='runs/W/angles-rain-like'" scripts/plot-angles.gp
if (!exists("prep")) prep = "rain-like"
if (!exists("out")) out = dir."/angles-".prep
data = dir."/".prep."-peaks.dat"
set xlabel "load angle {/Symbol q} (degrees from the vertical)"
set xrange [-90:90]
set xtics 30
set grid lc rgb "#e0e0e0"
set xzeroaxis lt 1 lc rgb "#a0a0a0"
set key outside bottom center horizontal Left reverse samplen 2 font ",11"
# measured value, se, x, x_se at columns c .. c+3 (zz max: 2, xz max: 6, xz min: 10);
# isotropic value, x at 14/15, 16/17, 18/19; orthotropic at 20/21, 22/23, 24/25
array mcol[3] = [2, 6, 10]
array icol[3] = [14, 16, 18]
array ocol[3] = [20, 22, 24]
array colour[3] = ["black", "#2050c0", "#c03020"]
array label[3] = ["{/Symbol s}_{zz} max", "{/Symbol s}_{xz} max", "{/Symbol s}_{xz} min"]
do for [fmt in "svg png"] {
  if (fmt eq "svg") { set terminal svg size 1100,520 font "Helvetica,14" background rgb "white" }
  else { set terminal pngcairo size 1100,520 font "Helvetica,12" }
  set output out.".".fmt
  set multiplot layout 1,2 title prep." : peaks of the bottom stress response against the load angle"
  set title "height"
  set ylabel "h {/Symbol s} / F_0"
  plot for [k=1:3] data using 1:mcol[k]:mcol[k]+1 with yerrorbars pt 7 ps 0.7 lc rgb colour[k] title label[k], \
       for [k=1:3] data using 1:icol[k] with lines lw 2 lc rgb colour[k] title (k == 1 ? "isotropic fit" : ""), \
       for [k=1:3] data using 1:ocol[k] with lines lw 1.5 dt 2 lc rgb colour[k] title (k == 1 ? "orthotropic fit" : "")
  set title "position"
  set ylabel "x / h"
  plot for [k=1:3] data using 1:mcol[k]+2:mcol[k]+3 with yerrorbars pt 7 ps 0.7 lc rgb colour[k] notitle, \
       for [k=1:3] data using 1:icol[k]+1 with lines lw 2 lc rgb colour[k] notitle, \
       for [k=1:3] data using 1:ocol[k]+1 with lines lw 1.5 dt 2 lc rgb colour[k] notitle
  unset multiplot
}
