#!/usr/bin/env bash
# The whole run's time left on the "[k/n]" lines (scripts/eta.awk through stage-run.sh):
# a DAG of five commands in two preparations, of which one was timed by an earlier run
# (its own log, 600 s), one finished in this run (120 s), one not done has no timed
# command of its stage and preparation. Checks the estimate: the own log's time, the mean
# of the group for a command without one, the untimed one named, the sum over the jobs.
# usage: stage_run_eta.sh SOURCE_DIR
set -u
src=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
run=$dir/runs/x
mkdir -p "$run/logs/a/s01" "$run/logs/a/s02" "$run/logs/b/s01"
line() { echo "scripts/stage-run.sh $run  build/bin/$1 --params $run/params/p.yaml --out $run/$2"; }
{ line prepare a/s01/deposit.h5; line prepare a/s02/deposit.h5; line prepare a/s03/deposit.h5
  line equilibrate a/s01/packing.h5; line prepare b/s01/deposit.h5; } > "$run/logs/.todo-7"
echo "stage-run: prepare a/s01/deposit.h5: exit 0 after 120 s" > "$run/logs/a/s01/deposit.h5.log"   # this run
echo "a/s01/deposit.h5" > "$run/logs/.done-7"
echo "stage-run: prepare a/s02/deposit.h5: exit 0 after 600 s" > "$run/logs/a/s02/deposit.h5.log"   # an earlier run
eta() { awk -v run_dir="$run" -v jobs="$1" -f "$src/scripts/eta.awk" "$run/logs/.done-7" "$run/logs/.todo-7"; }
# Left: a/s02 600 s (own), a/s03 (600 + 120) / 2 = 360 s (group mean), equilibrate a and
# prepare b untimed: 960 s on 2 jobs = 8 min, for 2 of 4.
got=$(eta 2)
[ "$got" = "about 8 min left on 2 jobs for 2 of 4, 2 not timed yet" ] || { echo "FAIL: got '$got'"; exit 1; }
# All timed: the equilibration and b's deposit timed earlier, one job: 960 + 60 + 30 s = 17.5 min.
echo "stage-run: equilibrate a/s01/packing.h5: exit 0 after 60 s" > "$run/logs/a/s01/packing.h5.log"
echo "stage-run: prepare b/s01/deposit.h5: exit 0 after 30 s" > "$run/logs/b/s01/deposit.h5.log"
got=$(eta 1)
[ "$got" = "about 18 min left on 1 job" ] || { echo "FAIL: got '$got'"; exit 1; }
# Nothing can be estimated: nothing printed. Through stage-run.sh the [k/n] line carries
# the estimate: left a/s02 600 s (own), a/s03 600 s (the group's one timing), b untimed.
rm "$run/logs/a/s02/deposit.h5.log" "$run/logs/a/s01/packing.h5.log" "$run/logs/b/s01/deposit.h5.log"
: > "$run/logs/a/s01/deposit.h5.log"
got=$(eta 2)
[ -z "$got" ] || { echo "FAIL: an estimate without any timing: '$got'"; exit 1; }
echo "stage-run: prepare a/s02/deposit.h5: exit 0 after 600 s" > "$run/logs/a/s02/deposit.h5.log"
err=$(GSR_DAG_ID=7 GSR_STAGES_TOTAL=5 GSR_DAG_JOBS=1 "$src/scripts/stage-run.sh" "$run" bash -c true build/bin/equilibrate \
  --out "$run/a/s01/packing.h5" 2>&1 >/dev/null)
grep -q '^\[2/5\] equilibrate a/s01/packing.h5: .* s; about 20 min left on 1 job for 2 of 3, 1 not timed yet$' <<<"$err" ||
  { echo "FAIL: the [k/n] line: $err"; exit 1; }
echo ok
