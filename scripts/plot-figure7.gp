# Figure 7 of Atman et al. 2005 (quick version): the change of the contact forces in
# response to the overload of one top grain, the force network before subtracted. Each
# contact is a segment between the two centres, width by |change| (decades), black =
# increase, red = decrease.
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
# Width classes by decades of |change| / largest change: (0.3, 1], (0.1, 0.3], (0.03, 0.1],
# (0.01, 0.03]; smaller changes are not drawn (the response decays away from the load).
lo(k) = (k == 4) ? 0.3 : (k == 3) ? 0.1 : (k == 2) ? 0.03 : 0.01
hi(k) = (k == 4) ? 1.01 : lo(k + 1)
cls(d, k) = (abs(d) > lo(k) * big && abs(d) <= hi(k) * big) ? 1 : NaN
do for [fmt in "svg png"] {
  if (fmt eq "svg") { set terminal svg size 1200,420 background rgb "white" }
  else { set terminal pngcairo size 1200,420 }
  set output out.".".fmt
  plot for [k=1:4] data using 1:($5 >= 0 ? $2 * cls($5, k) : NaN):3:4 with vectors nohead lw 0.5 * k * k lc rgb "black", \
       for [k=1:4] data using 1:($5 < 0 ? $2 * cls($5, k) : NaN):3:4 with vectors nohead lw 0.5 * k * k lc rgb "#d02020"
}
