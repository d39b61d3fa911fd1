#!/usr/bin/env bash
# Every stage command of the DAG goes through this (Makefile.pipeline): it keeps the
# stage's log and tells make's output where the run stands.
#   - the stage's standard error (log lines, progress) is copied to
#     RUN_DIR/logs/<target>.log (with CLUSTER=slurm the job writes it there itself);
#     standard output passes through (make redirects the tables printed there); its last
#     line, "stage-run: STAGE TARGET: exit CODE after SECONDS s", is added when it ends;
#   - a log whose run failed or was cut short (its last line is not "... exit 0 after ...")
#     is kept as RUN_DIR/logs/<target>.failed.log before the rerun writes a new one;
#   - when the stage ends, one line on standard error: "[k/n] stage target: 12.3 s", k counted in
#     RUN_DIR/logs/.done-$GSR_DAG_ID, n = GSR_STAGES_TOTAL (the top-level make target
#     counts them beforehand and removes the counter afterwards), and the whole run's time
#     left (scripts/eta.awk over RUN_DIR/logs/.todo-$GSR_DAG_ID, GSR_DAG_JOBS slots);
#     without GSR_DAG_ID (a file target made by itself) the line has no [k/n].
# The target is the value of --out (or --figure7); plan's is the run folder.
# usage: scripts/stage-run.sh RUN_DIR COMMAND ARGS...   (COMMAND may be RUN='s prefix)
set -u
run_dir=$1
shift
target= prev= stage=
for a in "$@"; do
  case $prev in --out | --figure7) target=$a ;; esac
  case $a in */bin/*) [ -n "$stage" ] || stage=$(basename "$a") ;; esac
  prev=$a
done
[ -n "$stage" ] || stage=$(basename "$1")
name=$(realpath -m --relative-to="$run_dir" -- "${target:-$run_dir}")
[ "$name" != . ] || name=$stage
log=$run_dir/logs/$name.log
mkdir -p "$(dirname "$log")"
failed_log=$run_dir/logs/$name.failed.log
if [ -s "$log" ] && ! tail -n 1 "$log" | grep -q ": exit 0 after "; then
  mv -f "$log" "$failed_log"
  echo "stage-run: $name: the log of its last run (it did not end with exit 0) is kept as $failed_log" >&2
fi
export GSR_STAGE_LOG=$log
start=$(date +%s.%N)
if [ -n "${GSR_SLURM_RESOURCES:-}" ]; then
  "$@"  # scripts/slurm-run.sh: the job's standard error goes to GSR_STAGE_LOG
  code=$?
else
  # standard error through tee (into the log and on), standard output straight on (fd 3)
  { "$@" 2>&1 1>&3 3>&- | tee "$log" >&2; } 3>&1
  code=${PIPESTATUS[0]}
fi
seconds=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN {printf "%.1f", b - a}')
# The last line of every log: what make status estimates the cost of a rerun from.
echo "stage-run: $stage $name: exit $code after $seconds s" >> "$log"
status="$seconds s"
[ "$code" = 0 ] || status="FAILED (exit $code) after $seconds s, log $log"
if [ -n "${GSR_DAG_ID:-}" ]; then  # a goal's DAG: counted
  counter=$run_dir/logs/.done-$GSR_DAG_ID
  echo "$name" >> "$counter"
  # The whole run's time left (scripts/eta.awk), from the DAG's commands run_dag listed.
  todo=$run_dir/logs/.todo-$GSR_DAG_ID eta=
  [ ! -f "$todo" ] || eta=$(awk -v run_dir="$run_dir" -v jobs="${GSR_DAG_JOBS:-1}" -f "$(dirname "$0")/eta.awk" "$counter" "$todo")
  echo "[$(wc -l < "$counter")/${GSR_STAGES_TOTAL:-?}] $stage $name: $status${eta:+; $eta}" >&2  # not stdout: make redirects tables from there
else  # a file target made by itself: nothing to count
  echo "$stage $name: $status" >&2
fi
exit "$code"
