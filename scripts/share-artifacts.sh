#!/usr/bin/env bash
# Copies the packings and responses one run has made into another run whose plan asks for
# the same ones: for each PREPARATION whose parameter files (params/prepare-P.yaml and
# params/equilibrate.yaml) are the same bytes in both runs, the packings of the samples TO's
# plan lists that FROM has, and their responses to each direction whose params/overload-D.yaml
# is the same bytes too. Both runs must be planned (make plan WORKFLOW=...). Samples are
# derived from the seed and the sample's number alone, so a copy is the artifact TO would
# compute (its golden lists check that).
# Only what is up to date in FROM is copied (no input of the stage that made it, its
# program in BIN included, is newer), and a file TO has with other bytes is left alone.
# usage: scripts/share-artifacts.sh FROM_RUNDIR TO_RUNDIR BIN PREPARATION...
set -euo pipefail
[ $# -ge 4 ] || { echo "usage: $0 FROM_RUNDIR TO_RUNDIR BIN PREPARATION..." >&2; exit 2; }
from=$1 to=$2 bin=$3; shift 3
for f in "$from/plan.mk" "$to/plan.mk"; do
  [ -f "$f" ] || { echo "share-artifacts: $f: no such file (plan the workflow first)" >&2; exit 2; }
done
samples=$(sed -n 's/^PLAN_SAMPLES := //p' "$to/plan.mk")

# The inputs of the stage that makes KIND (deposit, packing, response-D) of sample S of
# preparation P in run R: the prerequisites of its rule, as Makefile.pipeline states them.
repo=$(cd "$(dirname "$0")/.." && pwd)
patterns=$(env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -s -C "$repo" -f "$repo/Makefile.pipeline" stage-inputs BIN=@B@)
for kind in deposit packing response; do
  grep -q "^$kind " <<<"$patterns" || { echo "share-artifacts: make stage-inputs states no inputs of $kind" >&2; exit 2; }
done
inputs() {
  local r=$1 p=$2 s=$3 kind=$4 d= line
  case $kind in response-*) d=${kind#response-}; kind=response;; esac
  line=$(sed -n "s/^$kind //p" <<<"$patterns")
  line=${line//@R@/$r}; line=${line//@P@/$p}; line=${line//@S@/$s}; line=${line//@D@/$d}
  echo "${line//@B@/$bin}"
}
up_to_date() {  # up_to_date FILE INPUT...: FILE exists and no input is newer
  local file=$1 input; shift
  [ -f "$file" ] || return 1
  for input in "$@"; do [ "$input" -nt "$file" ] && return 1; done
  return 0
}

for prep in "$@"; do
  same=1
  for param in prepare-$prep.yaml equilibrate.yaml; do
    cmp -s "$from/params/$param" "$to/params/$param" || same=0
  done
  if [ $same = 0 ]; then
    echo "share-artifacts: the $prep parameters of $from and $to differ (or one does not plan $prep); $to computes its own $prep packings"
    continue
  fi
  kinds="deposit packing"
  for param in "$to"/params/overload-*.yaml; do
    [ -f "$param" ] && cmp -s "$param" "$from/params/${param##*/}" || continue
    d=${param##*/overload-}; kinds="$kinds response-${d%.yaml}"
  done
  copied=0 stale=0 kept=0
  for s in $samples; do
    # deposit, then packing, then the responses, each made from the packing: once the deposit
    # or the packing is missing, out of date or kept, nothing after it is shared.
    for kind in $kinds; do
      src="$from/$prep/$s/$kind.h5" dst="$to/$prep/$s/$kind.h5"
      next=continue; case $kind in deposit|packing) next=break;; esac
      [ -f "$src" ] || $next
      # shellcheck disable=SC2046  # the inputs are paths without spaces (run folders, BIN)
      up_to_date "$src" $(inputs "$from" "$prep" "$s" "$kind") || { stale=$((stale + 1)); $next; }
      if [ -f "$dst" ]; then
        cmp -s "$src" "$dst" || { kept=$((kept + 1)); $next; }
        [ "$src" -nt "$dst" ] || continue
      fi
      mkdir -p "$(dirname "$dst")"
      cp -p "$src" "$dst.tmp" && mv "$dst.tmp" "$dst"
      # The copy is up to date in TO as it is in FROM: no older than its inputs there (TO's
      # parameter files are the same bytes, but its plan may have just written them).
      # shellcheck disable=SC2046
      for input in $(inputs "$to" "$prep" "$s" "$kind"); do
        [ "$input" -nt "$dst" ] && touch -r "$input" "$dst"
      done
      copied=$((copied + 1))
    done
  done
  echo "share-artifacts: $prep: $copied files copied from $from to $to" \
    "($stale out of date there and $kept with other bytes here left alone)"
done
