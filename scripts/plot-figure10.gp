# Figures 10 and 11 of Atman et al. 2005: the bottom stress response of one preparation
# (points with error bars, the standard error over samples: h sigma_zz / F0 black circles,
# h sigma_xz / F0 grey open squares) and isotropic elasticity at the fitted nu (a wide
# translucent light-blue line: the joint fit of both directions; dark-red dashes on top of it, vertical
# panel: the fit of the vertical load alone), nu in the legend below the panels; the title
# gives the samples and overloads of each panel's profile.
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
  first = dir."/".prep."-".word(dirs, 1).".dat"
  caption = sprintf("%s: error bars are the standard error over %s samples", prep, header_count(first, "samples"))
  if (one_sample(first)) { caption = prep.": one sample, no error bars (the packing is the independent unit)"; set bars 0 }
  set multiplot layout 1,panels title caption
  do for [d in dirs] {
    data = dir."/".prep."-".d.".dat"
    set title sprintf("%s (%s overloads)", direction_title(d), header_count(data, "overloads"))
    fit = dir."/".prep."-fit-".d.".dat"
    stats fit using 6 nooutput
    nu_joint = STATS_min
    if (d eq "0deg") { stats fit using 7 nooutput; nu_vertical = STATS_min }
    if (d eq "0deg") {
      plot data using 1:2:3 with yerrorbars pt 7 ps 0.5 lc rgb "black" title "{/Symbol s}_{zz}", \
           data using 1:4:5 with yerrorbars pt 4 ps 0.5 lc rgb "#707070" title "{/Symbol s}_{xz}", \
           fit using 1:2 with lines lw 5 lc rgb "#509ecae1" title sprintf("elasticity, joint fit, {/Symbol n} = %.3f", nu_joint), \
           fit using 1:3 with lines lw 5 lc rgb "#509ecae1" notitle, \
           fit using 1:4 with lines lw 2 dt (12, 8) lc rgb "#a50f15" title sprintf("vertical-only fit, {/Symbol n} = %.3f", nu_vertical), \
           fit using 1:5 with lines lw 2 dt (12, 8) lc rgb "#a50f15" notitle
    } else {
      plot data using 1:2:3 with yerrorbars pt 7 ps 0.5 lc rgb "black" title "{/Symbol s}_{zz}", \
           data using 1:4:5 with yerrorbars pt 4 ps 0.5 lc rgb "#707070" title "{/Symbol s}_{xz}", \
           fit using 1:2 with lines lw 5 lc rgb "#509ecae1" title sprintf("elasticity, joint fit, {/Symbol n} = %.3f", nu_joint), \
           fit using 1:3 with lines lw 5 lc rgb "#509ecae1" notitle
    }
  }
  unset multiplot
}
