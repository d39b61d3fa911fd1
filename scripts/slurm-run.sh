#!/usr/bin/env bash
# Runs one stage command as a SLURM job (srun, which waits for it): the RUN= prefix that
# `make ... CLUSTER=slurm` puts before every stage command (docs/cluster.md).
#   - resources (cpus, memory, time limit) of the stage kind from $GSR_SLURM_RESOURCES
#     (workflows/slurm/<workflow>.conf, else default.conf);
#   - the job is named gsr-<stage>-<target>, and its standard error (log lines, progress)
#     goes to $GSR_SLURM_LOGS/<target, relative to the run folder>.log; standard output
#     passes through (make redirects the tables);
#   - extra srun options (partition, account, ...) from $SRUN_ARGS.
# A job that fails, is cancelled or runs out of time exits non-zero, so make stops; the
# stage's own temporary-file-and-rename leaves nothing at the target's name.
# usage: scripts/slurm-run.sh STAGE ARGS...
set -u
[ $# -ge 1 ] || { echo "usage: scripts/slurm-run.sh STAGE ARGS..." >&2; exit 2; }
stage=$(basename "$1")
resources=${GSR_SLURM_RESOURCES:?slurm-run: GSR_SLURM_RESOURCES is not set (make sets it with CLUSTER=slurm)}
logs=${GSR_SLURM_LOGS:?slurm-run: GSR_SLURM_LOGS is not set (make sets it with CLUSTER=slurm)}
[ -f "$resources" ] || { echo "slurm-run: no resource file $resources" >&2; exit 2; }
read -r cpus mem limit < <(awk -v k="$stage" '$1 == k {print $2, $3, $4; exit}' "$resources")
[ -n "${limit:-}" ] || { echo "slurm-run: $resources: no line for stage '$stage' (expected: $stage CPUS MEMORY_MB TIME)" >&2; exit 2; }

# The target: the value of --out (or --figure7, for response-summary).
target= prev=
for a in "$@"; do
  case $prev in --out | --figure7) target=$a ;; esac
  prev=$a
done
[ -n "$target" ] || target=$stage
run_dir=$(dirname "$logs")
name=$(realpath -m --relative-to="$run_dir" -- "$target")
[ "$name" != . ] || name=$stage  # plan: its target is the run folder
log=${GSR_STAGE_LOG:-$logs/$name.log}  # scripts/stage-run.sh names it the same way
mkdir -p "$(dirname "$log")"

job=gsr-$stage-${name//\//-}
# The log's first line names the job: the record of what SLURM ran (no accounting needed).
# shellcheck disable=SC2086 # SRUN_ARGS is a list of options
srun --job-name="$job" --ntasks=1 --cpus-per-task="$cpus" --mem="$mem" --time="$limit" --quiet \
  --error="$log" ${SRUN_ARGS:-} \
  /bin/sh -c 'echo "slurm job $SLURM_JOB_ID ($SLURM_JOB_NAME) on $(hostname -s), $SLURM_CPUS_PER_TASK cpus" >&2; exec "$@"' \
  sh "$@"
code=$?
if [ "$code" != 0 ]; then
  echo "slurm-run: job $job failed (exit $code); the end of its log $log:" >&2
  tail -n 5 "$log" >&2 2>/dev/null || true
fi
exit "$code"
