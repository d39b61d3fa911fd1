#!/usr/bin/env bash
# make clean: removes one workflow's run folder, after a yes. With a terminal on standard
# input it asks (y/N); without one (scripts, CI) it needs CONFIRM=1, else it prints what it
# would remove and the command that removes it, and exits 2. Nothing to remove: exit 0.
# usage: scripts/clean.sh RUN_DIR LOCK_FILE CONFIRM COMMAND_LINE
set -u
run_dir=$1 lock=$2 confirm=$3 command=$4
case $confirm in
  "" | 1) ;;
  *) echo "clean: CONFIRM=$confirm: expected CONFIRM=1 (remove without asking) or nothing" >&2; exit 2 ;;
esac
if [ ! -d "$run_dir" ]; then
  echo "clean: nothing to remove ($run_dir does not exist)"
  exit 0
fi
# A make running on the folder would recreate half of it: refuse rather than race it.
if [ -f "$lock" ]; then
  exec 9< "$lock"
  if ! flock -n 9; then
    echo "clean: a make is running on $run_dir (it holds $lock): wait for it to finish or stop it" >&2
    exit 2
  fi
fi
what="$run_dir ($(find "$run_dir" -type f | wc -l) files, $(du -sh "$run_dir" | cut -f1))"
if [ "$confirm" != 1 ]; then
  if [ -t 0 ]; then
    printf 'clean: remove %s? [y/N] ' "$what"
    read -r answer || answer=
    case $answer in
      y | Y | yes | YES) ;;
      *) echo "clean: nothing removed"; exit 0 ;;
    esac
  else
    echo "clean: would remove $what" >&2
    echo "clean: no terminal to ask; to remove it: $command CONFIRM=1" >&2
    exit 2
  fi
fi
echo "clean: removing $what; other workflows' runs are kept"
rm -rf "$run_dir"
