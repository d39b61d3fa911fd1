# Figure 6 of Atman et al. 2005: polar plots of the contact-normal angle distribution
# (black) and the contact-force orientation distribution (grey), rain-like (left) and
# grain-by-grain (right); angles from the horizontal; the circle is the isotropic 1/pi.
# usage: gnuplot -e "dir='runs/quick/summary'; out='runs/quick/figure6'" scripts/plot-figure6.gp
# Reads <dir>/rain-like-angles.dat and <dir>/grain-by-grain-angles.dat (packing-summary).
if (!exists("dir")) dir = "."
if (!exists("out")) out = dir."/figure6"
set angles degrees
set polar
set size ratio -1
unset border
unset xtics
unset ytics
unset raxis
set grid polar 30
set rrange [0:0.8]
set xrange [-0.8:0.8]
set yrange [-0.8:0.8]
set key bottom center horizontal samplen 2
set style line 1 lc rgb "black" lw 2
set style line 2 lc rgb "#909090" lw 2
set style line 3 lc rgb "#4060c0" lw 1 dt 2
set trange [0:360]
do for [fmt in "svg png"] {
  if (fmt eq "svg") { set terminal svg size 1000,520 font "Helvetica,14" background rgb "white" }
  else { set terminal pngcairo size 1000,520 font "Helvetica,12" }
  set output out.".".fmt
  set multiplot layout 1,2
  do for [prep in "rain-like grain-by-grain"] {
    f = dir."/".prep."-angles.dat"
    set title prep
    plot f u 1:2 w l ls 1 t "contact angle", \
         f u ($1+180):2 w l ls 1 notitle, \
         f u 1:4 w l ls 2 t "force orientation", \
         f u ($1+180):4 w l ls 2 notitle, \
         1/pi w l ls 3 t "isotropic"
  }
  unset multiplot
  unset output
}
