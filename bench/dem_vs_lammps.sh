#!/usr/bin/env bash
# Side-by-side timing: LAMMPS (run_bench.sh, deck in.rl) vs the engine (dem_window), same
# data, same law, same windows, interleaved A B A B, one thread each, medians, ratio.
# usage: bench/dem_vs_lammps.sh [N=900|3600] [REPS=3]
# env:   NRUN (default 20000, passed to both sides), LAMMPS_BENCH_DIR (default
#        <repo>/../shared/bench/lammps), BUILD_DIR (default <repo>/build; if its cache has
#        GSR_BENCH=OFF a private build in ${TMPDIR:-/tmp}/gsr_bench_build is used instead),
#        SCHEME (gear|vv_half, engine integrator, default gear).
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
N=${1:-900}; REPS=${2:-3}
export NRUN=${NRUN:-20000}
SCHEME=${SCHEME:-gear}
LB=${LAMMPS_BENCH_DIR:-$repo/../shared/bench/lammps}
LB=$(cd "$LB" && pwd)
export OMP_NUM_THREADS=1
BUILD_DIR=${BUILD_DIR:-$repo/build}
if [ -f "$BUILD_DIR/CMakeCache.txt" ] && grep -q '^GSR_BENCH:BOOL=OFF' "$BUILD_DIR/CMakeCache.txt"; then
  BUILD_DIR=${TMPDIR:-/tmp}/gsr_bench_build
fi
if [ ! -f "$BUILD_DIR/CMakeCache.txt" ]; then
  cmake -S "$repo" -B "$BUILD_DIR" -DGSR_BENCH=ON >/dev/null
fi
cmake --build "$BUILD_DIR" -j2 --target dem_window >/dev/null
WIN=$BUILD_DIR/bin/dem_window
RL=$LB/data/rl_N${N}_s1.data; SET=$LB/data/settled_N${N}.data
[ -f "$RL" ] && [ -f "$SET" ] || { echo "dem_vs_lammps.sh: no data for N=$N in $LB/data" >&2; exit 2; }
tmp=$(mktemp -d)
echo "# N=$N REPS=$REPS NRUN=$NRUN scheme=$SCHEME lammps=$LB engine=$WIN tmp=$tmp"
echo "# load before: $(cut -d' ' -f1-3 /proc/loadavg)"
for r in $(seq 1 "$REPS"); do
  # A: LAMMPS, one repetition (fall0, fall1 in one run; dense from the settled file)
  BENCH_OUT=$tmp/lmp_r$r bash "$LB/run_bench.sh" "$N" 1 >"$tmp/lmp_r$r.txt" 2>&1
  for w in fall0 fall1 dense; do
    v=$(awk -v w="$w" '$1=="lammps_ns_per_particle_step" && $3=="phase="w {sub("median=","",$4); print $4}' "$tmp/lmp_r$r.txt")
    echo "lammps $w $v" >>"$tmp/values"
  done
  # B: engine, the same three windows
  for w in fall0 fall1 dense; do
    f=$RL; [ "$w" = dense ] && f=$SET
    "$WIN" "$f" "$w" "$NRUN" "$SCHEME" >"$tmp/gsr_${w}_r$r.txt" 2>"$tmp/gsr_${w}_r$r.err"
    v=$(awk '{for (i=1;i<=NF;i++) if ($i ~ /^value=/) {sub("value=","",$i); print $i}}' "$tmp/gsr_${w}_r$r.txt")
    echo "engine $w $v" >>"$tmp/values"
  done
  echo "# rep $r: $(grep -c . "$tmp/values") values, load $(cut -d' ' -f1 /proc/loadavg)"
done
median() { sort -g | awk '{a[NR]=$1} END{print (NR%2)? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
echo "# all runs (ns per mobile particle-step):"
for side in lammps engine; do
  for w in fall0 fall1 dense; do
    echo "#   $side $w: $(awk -v s=$side -v w=$w '$1==s && $2==w {printf "%s ", $3}' "$tmp/values")"
  done
done
printf "%-7s %12s %12s %10s\n" window lammps_ns engine_ns "lammps/engine"
for w in fall0 fall1 dense; do
  l=$(awk -v w=$w '$1=="lammps" && $2==w {print $3}' "$tmp/values" | median)
  e=$(awk -v w=$w '$1=="engine" && $2==w {print $3}' "$tmp/values" | median)
  printf "%-7s %12.2f %12.2f %10.3f\n" "$w" "$l" "$e" "$(awk -v l="$l" -v e="$e" 'BEGIN{print l/e}')"
done
echo "# load after: $(cut -d' ' -f1-3 /proc/loadavg); raw output kept in $tmp"
