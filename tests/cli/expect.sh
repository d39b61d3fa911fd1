#!/usr/bin/env bash
# usage: expect.sh EXIT_CODE REGEX -- COMMAND [ARGS...]
# Runs COMMAND; passes if it exits with EXIT_CODE and its stderr+stdout match REGEX.
set -u
want=$1 pattern=$2
shift 3
out=$("$@" 2>&1)
got=$?
echo "$out"
if [ "$got" != "$want" ]; then
  echo "FAIL: exit code $got, expected $want" >&2
  exit 1
fi
if ! grep -Eq -- "$pattern" <<<"$out"; then
  echo "FAIL: output does not match /$pattern/" >&2
  exit 1
fi
echo "ok: exit $got, output matches /$pattern/"
