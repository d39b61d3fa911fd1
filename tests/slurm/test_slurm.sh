#!/usr/bin/env bash
# make -f Makefile.pipeline test-slurm: the pipeline on a local one-node SLURM cluster.
#  1. starts the cluster if it is not running (scripts/local-slurm.sh, as root; it installs
#     slurm-wlm and munge if missing);
#  2. runs the ci study (figure 9 and the report) with every stage as a SLURM job
#     (CLUSTER=slurm), lists the jobs, and compares every output with golden/ci
#     (scripts/check-golden.sh: bytes of the tables and figures, contents of the artifacts);
#  3. cancels a job mid-run (scancel): make must stop with an error and leave nothing at
#     the job's target; a rerun must complete with the bytes of a run without SLURM;
#  4. stops the cluster if it started it (also on failure).
# Exit 0 if all holds, 1 on any difference, 77 if the cluster cannot be started here.
# usage: tests/slurm/test_slurm.sh [BUILD_DIR]
set -u
src=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$src/build}" && pwd)
cd "$src"
dir=$(mktemp -d)
started=0
cleanup() {
  [ "$started" = 0 ] || scripts/local-slurm.sh stop >/dev/null
  rm -rf "$dir"
}
trap cleanup EXIT
fail() { echo "test-slurm: FAIL: $*"; exit 1; }

if ! scripts/local-slurm.sh status; then
  scripts/local-slurm.sh start || { echo "test-slurm: skipped: the local SLURM cluster does not start here"; exit 77; }
  started=1
fi
eval "$(scripts/local-slurm.sh env)"
sinfo

echo "== the ci study, every stage a SLURM job (make -j2)"
mk() { make -f Makefile.pipeline --no-print-directory SKIP_BUILD=1 BUILD="$build" CLUSTER=slurm "$@"; }
t0=$(date +%s)
mk WORKFLOW=ci RUNS="$dir/runs" study -j2 > "$dir/make.log" 2>&1 || { tail -20 "$dir/make.log"; fail "the ci study failed under SLURM"; }
echo "done in $(( $(date +%s) - t0 )) s; the jobs SLURM ran (first line of each job's log):"
find "$dir/runs/ci/logs" -name '*.log' -exec head -n 1 {} \; | sort -k3,3n | sed 's/^/  /'
jobs=$(find "$dir/runs/ci/logs" -name '*.log' | wc -l)
stages=$(grep -c "slurm-run.sh" "$dir/make.log")
[ "$jobs" = "$stages" ] || fail "$stages stage commands but $jobs job logs"
scripts/check-golden.sh "$dir/runs/ci" golden/ci "$build/bin/artifact-check" || fail "the ci study under SLURM differs from golden/ci"
echo "golden/ci: $(wc -l < golden/ci/FILES_SHA256) files and $(wc -l < golden/ci/CONTENT_SHA256) artifact contents match"

echo "== scancel of a job mid-run"
work=$dir/cancel
mkdir -p "$work/workflows"
cp tests/data/workflows/slow-gg.yaml "$work/workflows/slowgg.yaml"
cp -r Makefile.pipeline scripts "$work/"
cp -r workflows/slurm "$work/workflows/"
cd "$work"
target=runs/slowgg/grain-by-grain/s01/deposit.h5
job=gsr-prepare-grain-by-grain-s01-deposit.h5
make -f Makefile.pipeline --no-print-directory SKIP_BUILD=1 BUILD="$build" WORKFLOW=slowgg RUNS=reference packings \
  > reference.log 2>&1 || fail "the run without SLURM failed"
mk WORKFLOW=slowgg packings > cancelled.log 2>&1 &
make_pid=$!
for _ in $(seq 600); do
  squeue -h -n "$job" -t RUNNING -o %i | grep -q . && break
  sleep 0.1
done
id=$(squeue -h -n "$job" -t RUNNING -o %i)
[ -n "$id" ] || { wait "$make_pid"; fail "job $job never ran"; }
sleep 1
scancel "$id"
echo "cancelled job $id ($job)"
wait "$make_pid" && fail "make exited 0 after its job was cancelled"
echo "make stopped with an error: $(grep -m1 -E 'slurm-run: job|srun: error|\*\*\*' cancelled.log)"
[ ! -e "$target" ] || fail "the cancelled job left $target"
mk -n WORKFLOW=slowgg packings 2>/dev/null | grep -q "$target" || fail "make would not rerun the cancelled job"
mk WORKFLOW=slowgg packings > rerun.log 2>&1 || fail "the rerun failed"
for f in grain-by-grain/s01/deposit.h5 grain-by-grain/s01/packing.h5; do
  cmp "runs/slowgg/$f" "reference/slowgg/$f" || fail "$f after the rerun differs from the run without SLURM"
done
echo "rerun: deposit.h5 and packing.h5 byte-identical to the run without SLURM"
echo "test-slurm: ok"
