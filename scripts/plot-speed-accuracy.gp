# The speed-vs-accuracy chart (docs/speed-accuracy.md): error against cost for each method.
# usage: gnuplot -e "dir='runs/methods'; out='runs/methods/speed-accuracy'" scripts/plot-speed-accuracy.gp
# Inputs (bench/speed_accuracy.cpp, bench/cvode_overload.cpp; CSV scene,method,setting,error,cpu,evaluations,note):
#   dir/speed-accuracy-two-disc.csv, dir/speed-accuracy-overload.csv, dir/cvode-overload.csv (optional)
if (!exists("out")) out = dir."/speed-accuracy"
set datafile separator ","
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set grid
set key bottom left font ",9"
# Rows of one scene and method: the error, else NaN (gnuplot skips it).
pick(scene, method) = (strcol(1) eq scene && strcol(2) eq method && column(4) > 0) ? column(4) : NaN
# cvode-overload.csv: method,setting,response_error,max_position_error,cpu_s,... (bench/cvode_overload.cpp)
# (rows whose run stopped at an event, e.g. CVODE at rtol 1e-4, are left out: their error
# is not over the same window)
cpick(method) = (strcol(1) eq method && strcol(3) ne "reference" && strcol(9) eq "none" && column(3) > 0) ? column(3) : NaN
two = dir."/speed-accuracy-two-disc.csv"
ovl = dir."/speed-accuracy-overload.csv"
cvo = dir."/cvode-overload.csv"
have_cvode = system("test -s '".cvo."' && echo 1 || echo 0") + 0
do for [fmt in "svg png"] {
  if (fmt eq "svg") { set terminal svg size 1100,850 background rgb "white" font "Helvetica,12" }
  else { set terminal pngcairo size 1100,850 font "Helvetica,11" }
  set output out.".".fmt
  set key default
  set key bottom left font ",9"
  set multiplot layout 2,2
  set xlabel "force evaluations"
  set ylabel "max velocity error / u0"
  set title "two-disc collision, head-on (vs exact)"
  plot two using 6:(pick("two-disc-head-on", "gear4")) with linespoints pt 7 title "Gear4, t_c/10 ... t_c/200", \
       two using 6:(pick("two-disc-head-on", "vv_extrapolated")) with linespoints pt 5 title "Verlet (extrapolated v)", \
       two using 6:(pick("two-disc-head-on", "cvode")) with linespoints pt 9 title "CVODE rtol 1e-4 ... 1e-10"
  set title "two-disc, oblique with friction (vs CVODE 1e-12)"
  plot two using 6:(pick("two-disc-oblique", "gear4")) with linespoints pt 7 title "Gear4", \
       two using 6:(pick("two-disc-oblique", "vv_extrapolated")) with linespoints pt 5 title "Verlet (extrapolated v)", \
       two using 6:(pick("two-disc-oblique", "gear4-trapezoid")) with linespoints pt 6 dt 2 title "Gear4, trapezoid spring", \
       two using 6:(pick("two-disc-oblique", "vv_extrapolated-trapezoid")) with linespoints pt 4 dt 2 title "Verlet, trapezoid spring", \
       two using 6:(pick("two-disc-oblique", "cvode")) with linespoints pt 9 title "CVODE"
  set xlabel "CPU seconds per overload"
  set ylabel "relative error of the bottom response"
  set title "overload to rest, ci packing (vs static, polished)"
  # The accuracy the study needs: far below the profiles' 5 % standard error over samples.
  set arrow 1 from graph 0, first 1e-3 to graph 1, first 1e-3 nohead dt 2 lw 1.5 lc rgb "#606060"
  set label 1 "target 10^{-3} (profiles: 5 % errors)" at graph 0.98, first 1.5e-3 right font ",9" tc rgb "#606060"
  set key at graph 0.98, graph 0.6 right center Left reverse  # the empty band between the raw and the polished runs
  plot ovl using 5:(pick("overload", "gear4")) with linespoints pt 7 ps 1.2 lc rgb "#1f4fa0" title "Gear4 t_c/50...200, raw", \
       ovl using 5:(pick("overload", "gear4+polish")) with linespoints pt 6 ps 1.6 lc rgb "#1f4fa0" dt 2 title "Gear4 + polish", \
       ovl using 5:(pick("overload", "vv_half")) with linespoints pt 5 ps 1.2 lc rgb "#c03020" title "Verlet half-step t_c/10...200, raw", \
       ovl using 5:(pick("overload", "vv_half+polish")) with linespoints pt 4 ps 1.6 lc rgb "#c03020" dt 2 title "Verlet half-step + polish", \
       ovl using 5:(pick("overload", "gear4-trapezoid+polish")) with linespoints pt 12 ps 1.6 lc rgb "#4fa01f" dt 3 title "Gear4 + polish, trapezoid spring", \
       ovl using 5:(pick("overload", "static")) with points pt 13 ps 2.5 lc rgb "black" title "static, one solve"
  unset arrow 1
  unset label 1
  set key default
  set key bottom left font ",9"
  set title "overload, fixed 1000 t_c window (vs CVODE 1e-12)"
  if (have_cvode) {
    plot cvo using 5:(cpick("gear4")) with linespoints pt 7 title "Gear4", \
         cvo using 5:(cpick("velocity_verlet")) with linespoints pt 5 title "Verlet (extrapolated v)", \
         cvo using 5:(cpick("gear4-trapezoid")) with linespoints pt 6 dt 2 title "Gear4, trapezoid spring", \
         cvo using 5:(cpick("velocity_verlet-trapezoid")) with linespoints pt 4 dt 2 title "Verlet, trapezoid spring", \
         cvo using 5:(cpick("cvode")) with linespoints pt 9 title "CVODE rtol 1e-6 ... 1e-10"
  }
  unset multiplot
}
