#!/usr/bin/env bash
# Starts a goal of the pipeline as a make of its own that outlives the shell (a lost
# login, a closed laptop lid over ssh): detached from the terminal (setsid), immune to hangups
# (nohup), its output in a log beside the run folder. With CLUSTER=slurm that make on the
# login node submits the stage jobs as an attended one would (docs/cluster.md). The
# variables given to `make detach` (WORKFLOW=, CLUSTER=, SET=, JOBS=, ...) reach the new
# make through the environment, as they reach any sub-make; make's own job slots do not
# (it is a top-level make of its own, with JOBS stages at once).
# usage: scripts/detach.sh RUNS WORKFLOW GOAL   (Makefile.pipeline's detach target)
set -u
runs=$1 workflow=$2 goal=$3
[ -n "$goal" ] || { echo "detach: GOAL= is empty; expected a goal such as GOAL=report or GOAL=figure9" >&2; exit 2; }
mkdir -p "$runs"
log=$runs/$workflow.make-$(date -u +%Y%m%dT%H%M%SZ).log
unset MAKEFLAGS MFLAGS MAKELEVEL
setsid nohup make -f Makefile.pipeline --no-print-directory "$goal" > "$log" 2>&1 < /dev/null &
pid=$!
echo "detach: make $goal WORKFLOW=$workflow runs as process $pid, detached from this terminal; its output: $log"
where=WORKFLOW=$workflow
[ "$runs" = runs ] || where="$where RUNS=$runs"
echo "  follow it:   tail -f $log   (or make -f Makefile.pipeline status $where)"
echo "  stop it:     kill -- -$pid   (its process group: make and the stages it runs)"
