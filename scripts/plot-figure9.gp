# Figures 8 and 9 of Atman et al. 2005: the bottom stress response h sigma/F0 against x/h,
# rain-like (blue circles, solid) and grain-by-grain (orange squares, dashed) on the same
# axes, one panel per load direction (the paper's: vertical on the left, 45 degrees on the
# right), error bars = standard error over samples (none for a preparation of one sample);
# the legend gives the samples and the
# overloads used (the table headers of profile-table). col = 2 for sigma_zz (figure 8), 4 for sigma_xz (figure 9); dirs = the
# workflow's direction tags (runs/W/plan.mk's PLAN_DIRECTIONS). With fits = the folder of
# profile-table's fit tables (runs/W/fits), each preparation's isotropic elasticity at its
# jointly fitted nu is drawn over its points, a thin line in its colour and dash.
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
# Rain-like and grain-by-grain apart in colour, marker and dash alike (grey print too).
set style line 1 lc rgb "#1b4f9c" pt 7 ps 0.6 lw 1.5 dt 1
set style line 2 lc rgb "#d95f02" pt 4 ps 0.7 lw 1.5 dt 2
set bmargin 5
set offsets 0, 0, graph 0.2, 0  # room for the legend above the curves
do for [fmt in "svg png"] {
  if (fmt eq "svg") { set terminal svg size panels_width,420 font "Helvetica,14" background rgb "white" }
  else { set terminal pngcairo size panels_width,420 font "Helvetica,12" }
  set output out.".".fmt
  set multiplot layout 1,panels
  tables = 0
  ones = 0  # tables of one sample: no error over samples (nan), no bar drawn
  do for [d in dirs] {
    do for [f in dir."/rain-like-".d.".dat ".dir."/grain-by-grain-".d.".dat"] {
      if (file_exists(f)) { tables = tables + 1; if (one_sample(f)) { ones = ones + 1 } }
    }
  }
  bars = "error bars: standard error of the mean over samples"
  if (ones > 0) { set bars 0 }  # no caps where there is no bar
  if (ones > 0 && ones < tables) { bars = bars." (none for a preparation of one sample)" }
  if (ones > 0 && ones == tables) { bars = "one sample: no error bars (the packing is the independent unit)" }
  set label 1 bars at screen 0.5, screen 0.03 center font ",11"
  do for [d in dirs] {
    set title direction_title(d)
    rl = dir."/rain-like-".d.".dat"
    gg = dir."/grain-by-grain-".d.".dat"
    # A workflow of one preparation draws that one alone.
    has_rl = file_exists(rl)
    has_gg = file_exists(gg)
    rl_title = has_rl ? sprintf("rain-like (%s samples, %s overloads)", header_count(rl, "samples"), header_count(rl, "overloads")) : ""
    gg_format = has_rl ? "grain-by-grain (%s, %s)" : "grain-by-grain (%s samples, %s overloads)"
    gg_title = has_gg ? sprintf(gg_format, header_count(gg, "samples"), header_count(gg, "overloads")) : ""
    if (exists("fits")) {
      # The fit tables: x/h, joint-fit zz, xz, vertical-fit zz, xz, nu joint, vertical.
      rl_fit = fits."/rain-like-fit-".d.".dat"
      gg_fit = fits."/grain-by-grain-fit-".d.".dat"
      fit_col = (col == 2) ? 2 : 3
      if (has_rl) { stats rl_fit using 6 nooutput; rl_nu = STATS_min }
      if (has_gg) { stats gg_fit using 6 nooutput; gg_nu = STATS_min }
      if (has_rl && has_gg) {
        plot rl using 1:col:col+1 with yerrorbars ls 1 title rl_title, \
             gg using 1:col:col+1 with yerrorbars ls 2 title gg_title, \
             rl_fit using 1:fit_col with lines ls 1 lw 1.2 title sprintf("isotropic elasticity, {/Symbol n} = %.3f", rl_nu), \
             gg_fit using 1:fit_col with lines ls 2 lw 1.2 title sprintf("isotropic elasticity, {/Symbol n} = %.3f", gg_nu)
      } else { if (has_rl) {
        plot rl using 1:col:col+1 with yerrorbars ls 1 title rl_title, \
             rl_fit using 1:fit_col with lines ls 1 lw 1.2 title sprintf("isotropic elasticity, {/Symbol n} = %.3f", rl_nu)
      } else {
        plot gg using 1:col:col+1 with yerrorbars ls 2 title gg_title, \
             gg_fit using 1:fit_col with lines ls 2 lw 1.2 title sprintf("isotropic elasticity, {/Symbol n} = %.3f", gg_nu)
      } }
    } else {
      if (has_rl && has_gg) {
        plot rl using 1:col:col+1 with yerrorlines ls 1 title rl_title, \
             gg using 1:col:col+1 with yerrorlines ls 2 title gg_title
      } else { if (has_rl) {
        plot rl using 1:col:col+1 with yerrorlines ls 1 title rl_title
      } else {
        plot gg using 1:col:col+1 with yerrorlines ls 2 title gg_title
      } }
    }
    unset label 1
  }
  unset multiplot
}
