#!/usr/bin/env bash
# Runs a sub-make while holding the lock of its run folder, so that a second make started on
# the same folder stops at once instead of racing the first on the same temporary files.
# usage: scripts/one-make.sh LOCK_FILE MAKE [ARGS...]
set -u
lock=$1
shift
mkdir -p "$(dirname "$lock")"
exec 9> "$lock"
if ! flock -n 9; then
  echo "another make is running on this run folder (it holds $lock): wait for it to finish or stop it" >&2
  exit 2
fi
exec "$@"
