# The stability map (docs/stability.md): the derived limit w dt of one damped linear contact
# against its damping ratio, and where real packings become unstable.
# usage: gnuplot -e "dir='runs/methods'; out='runs/methods/stability-map'" scripts/plot-stability-map.gp
# Inputs (bench/stability_map.cpp): dir/stability-limits.csv (zeta,gear4,vv_extrapolated,vv_half)
# and dir/stability-<packing>.csv (one row per scheme and zeta; column 11 = w_n dt at blow-up).
if (!exists("out")) out = dir."/stability-map"
set datafile separator ","
set grid
set key top right font ",10"
set xlabel "damping ratio zeta of the normal contact"
set ylabel "w_n dt  (w_n = sqrt(k_n / m_eff) of the lightest pair)"
set xrange [0:1.6]
set yrange [0:2.2]
lim = dir."/stability-limits.csv"
rl = dir."/stability-rain-like.csv"
gg = dir."/stability-grain-by-grain.csv"
sel(s) = (strcol(2) eq s) ? column(11) : NaN
# The limit the engine enforces, in the same units: w_n dt_max = (w_n dt at blow-up) / f_unstable.
enforced(s) = (strcol(2) eq s) ? column(11) / column(8) : NaN
do for [fmt in "svg png"] {
  if (fmt eq "svg") { set terminal svg size 800,520 background rgb "white" font "Helvetica,12" }
  else { set terminal pngcairo size 800,520 font "Helvetica,11" }
  set output out.".".fmt
  plot lim using 1:2 every ::1 with lines lw 2 lc rgb "#1f5fbf" title "Gear4, one contact (derived)", \
       lim using 1:4 every ::1 with lines lw 2 lc rgb "#c03030" title "Verlet half-step, one contact", \
       rl using 3:(sel("gear4")) with points pt 7 lc rgb "#1f5fbf" title "Gear4, ci packing RL (measured)", \
       gg using 3:(sel("gear4")) with points pt 5 lc rgb "#1f5fbf" title "Gear4, ci packing GG", \
       rl using 3:(sel("vv_half")) with points pt 7 lc rgb "#c03030" title "Verlet, ci packing RL", \
       gg using 3:(sel("vv_half")) with points pt 5 lc rgb "#c03030" title "Verlet, ci packing GG", \
       rl using 3:(enforced("gear4")) with lines dt 3 lw 2 lc rgb "#1f5fbf" title "Gear4: the engine refuses above", \
       rl using 3:(enforced("vv_half")) with lines dt 3 lw 2 lc rgb "#c03030" title "Verlet: the engine refuses above", \
       pi/50 with lines dt 2 lc rgb "black" title "the workflows' dt = t_c/50"
}
