#!/usr/bin/env bash
# The error of a WORKFLOW= that names no file: the workflows there are, and the nearest
# name (scripts/nearest-name.sh) when one is close. Exits 2.
# usage: no-workflow.sh NAME FILE
set -u
name=$1 file=$2
have=$(ls workflows/*.yaml 2>/dev/null | sed 's|^workflows/||; s|\.yaml$||' | tr '\n' ' ')
# shellcheck disable=SC2086  # the names are words
near=$("$(dirname "$0")/nearest-name.sh" "$name" $have)
echo "no workflow file '$file'${near:+; did you mean WORKFLOW=$near?} (workflows: ${have% })" >&2
exit 2
