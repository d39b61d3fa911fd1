# Figure 7 of Atman et al. 2005 (quick version): the change of the contact forces in
# response to the overload of one top grain, the force network before subtracted. Each
# contact is a segment between the two centres, width by |change|, black = increase,
# red = decrease; the arrow marks the load point.
# usage: gnuplot -e "data='runs/W/figure7.dat'; out='runs/W/figure7'" scripts/plot-figure7.gp
# (data from: response-summary --in response-<dir>.h5 --figure7 runs/W/figure7.dat)
if (!exists("out")) out = "figure7"
stats data using 5 nooutput
big = (abs(STATS_min) > abs(STATS_max)) ? abs(STATS_min) : abs(STATS_max)
set size ratio -1
unset key
unset xtics
unset ytics
set border 0
# Four width classes of |change| (quarters of the largest), increases then decreases.
cls(d, k) = (abs(d) > (k - 1) * big / 4 && abs(d) <= k * big / 4) ? 1 : NaN
do for [fmt in "svg png"] {
  if (fmt eq "svg") { set terminal svg size 1200,420 background rgb "white" }
  else { set terminal pngcairo size 1200,420 }
  set output out.".".fmt
  plot for [k=1:4] data using 1:($5 >= 0 ? $2 * cls($5, k) : NaN):3:4 with vectors nohead lw 0.3 + 1.6 * k lc rgb "black", \
       for [k=1:4] data using 1:($5 < 0 ? $2 * cls($5, k) : NaN):3:4 with vectors nohead lw 0.3 + 1.6 * k lc rgb "#d02020"
}
