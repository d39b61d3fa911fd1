# Figure 6 of Atman et al. 2005: polar plots of the contact-normal angle distribution
# (black, solid) and the contact-force orientation distribution (orange, dashed), rain-like
# (left) and grain-by-grain (right); angles from the horizontal; the radius is the
# probability density per radian, with grid circles at 0.2, 0.4, 0.6 (said in a note
# rather than as tic labels, which would sit on the curves) and the isotropic 1/pi dashed.
# usage: gnuplot -e "dir='runs/quick/summary'; out='runs/quick/figure6'" scripts/plot-figure6.gp
# Reads <dir>/rain-like-angles.dat and <dir>/grain-by-grain-angles.dat (packing-summary).
if (!exists("dir")) dir = "."
if (!exists("out")) out = dir."/figure6"
load "scripts/plot-header.gp"
set angles degrees
set polar
set size ratio -1
unset border
unset xtics
unset ytics
unset raxis
set rrange [0:0.7]
set xrange [-0.7:0.7]
set yrange [-0.7:0.7]
set rtics 0.2 format ""
set grid polar 30 rtics
set key bottom center horizontal samplen 3
set bmargin 4
set style line 1 lc rgb "black" lw 2
set style line 2 lc rgb "#d95f02" lw 2 dt (8, 4)
set style line 3 lc rgb "#4060c0" lw 1 dt 2
set trange [0:360]
preps = ""  # the preparations there are tables of: a workflow may plan one
do for [prep in "rain-like grain-by-grain"] {
  if (file_exists(dir."/".prep."-angles.dat")) { preps = preps.(preps eq "" ? "" : " ").prep }
}
do for [fmt in "svg png"] {
  if (fmt eq "svg") { set terminal svg size 500 * words(preps),520 font "Helvetica,14" background rgb "white" }
  else { set terminal pngcairo size 500 * words(preps),520 font "Helvetica,12" }
  set output out.".".fmt
  set multiplot layout 1,words(preps)
  set label 1 "radius: probability density per radian; grid circles at 0.2, 0.4, 0.6" at screen 0.5, screen 0.03 center font ",11"
  do for [prep in preps] {
    f = dir."/".prep."-angles.dat"
    set title sprintf("%s (%s packings)", prep, header_count(f, "samples"))
    plot f u 1:2 w l ls 1 t "contact angle", \
         f u ($1+180):2 w l ls 1 notitle, \
         f u 1:4 w l ls 2 t "force orientation", \
         f u ($1+180):4 w l ls 2 notitle, \
         1/pi w l ls 3 t "isotropic"
    unset label 1
  }
  unset multiplot
  unset output
}
