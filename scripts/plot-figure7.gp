# Figure 7 of Atman et al. 2005: the change of the contact forces in response to the
# overload of one top grain, the force network before subtracted, the load grain in the
# middle of the (periodic) width. Each contact is a segment between the two centres,
# bolder for larger changes (by decades of |change| / largest change), black = increase,
# red = decrease; the blue arrow is the applied force F0.
# usage: gnuplot -e "data='runs/W/figure7.dat'; out='runs/W/figure7'" scripts/plot-figure7.gp
# (data from: response-summary --in response-<dir>.h5 --figure7 runs/W/figure7.dat;
# index 0 the contacts, index 1 the force)
if (!exists("out")) out = "figure7"
stats data index 0 using 5 nooutput
big = (abs(STATS_min) > abs(STATS_max)) ? abs(STATS_min) : abs(STATS_max)
set size ratio -1
unset xtics
unset ytics
set border 0
set key outside top center horizontal samplen 2 font ",10"
# Width classes by decades of |change| / largest change: (0.3, 1], (0.1, 0.3], (0.03, 0.1],
# (0.01, 0.03]; smaller changes are not drawn (the response decays away from the load).
lo(k) = (k == 4) ? 0.3 : (k == 3) ? 0.1 : (k == 2) ? 0.03 : 0.01
hi(k) = (k == 4) ? 1.01 : lo(k + 1)
cls(d, k) = (abs(d) > lo(k) * big && abs(d) <= hi(k) * big) ? 1 : NaN
label(k) = (k == 4) ? "> 0.3" : (k == 3) ? "0.1 - 0.3" : (k == 2) ? "0.03 - 0.1" : "0.01 - 0.03"
do for [fmt in "svg png"] {
  if (fmt eq "svg") { set terminal svg size 1200,480 background rgb "white" }
  else { set terminal pngcairo size 1200,480 }
  set output out.".".fmt
  plot for [k=4:1:-1] data index 0 using 1:($5 >= 0 ? $2 * cls($5, k) : NaN):3:4 with vectors nohead \
         lw 0.5 * k * k lc rgb "black" title "increase ".label(k)." of the largest", \
       for [k=4:1:-1] data index 0 using 1:($5 < 0 ? $2 * cls($5, k) : NaN):3:4 with vectors nohead \
         lw 0.5 * k * k lc rgb "#d02020" title (k == 4 ? "decrease (same widths)" : ""), \
       data index 1 using 1:2:3:4 with vectors head filled size screen 0.012,20 lw 3 lc rgb "#2060d0" title "F0"
}
