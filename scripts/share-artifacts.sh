#!/usr/bin/env bash
# Copies the packings and responses one run has made into another run whose plan asks for
# the same ones: for each PREPARATION whose parameter files (params/prepare-P.yaml and
# params/equilibrate.yaml) are the same bytes in both runs, the packings of the samples TO's
# plan lists that FROM has, and their responses to each direction whose params/overload-D.yaml
# is the same bytes too. Both runs must be planned (make plan WORKFLOW=...). Samples are
# derived from the seed and the sample's number alone, so a copy is the artifact TO would
# compute (its golden lists check that).
# usage: scripts/share-artifacts.sh FROM_RUNDIR TO_RUNDIR PREPARATION...
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 FROM_RUNDIR TO_RUNDIR PREPARATION..." >&2; exit 2; }
from=$1 to=$2; shift 2
for f in "$from/plan.mk" "$to/plan.mk"; do
  [ -f "$f" ] || { echo "share-artifacts: $f: no such file (plan the workflow first)" >&2; exit 2; }
done
samples=$(sed -n 's/^PLAN_SAMPLES := //p' "$to/plan.mk")
for prep in "$@"; do
  same=1
  for f in prepare-$prep.yaml equilibrate.yaml; do
    cmp -s "$from/params/$f" "$to/params/$f" || same=0
  done
  if [ $same = 0 ]; then
    echo "share-artifacts: the $prep parameters of $from and $to differ; $to computes its own $prep packings"
    continue
  fi
  kinds="deposit packing"
  for f in "$to"/params/overload-*.yaml; do
    [ -f "$f" ] && cmp -s "$f" "$from/params/${f##*/}" || continue
    d=${f##*/overload-}; kinds="$kinds response-${d%.yaml}"
  done
  copied=0
  for s in $samples; do
    for kind in $kinds; do
      src="$from/$prep/$s/$kind.h5" dst="$to/$prep/$s/$kind.h5"
      [ -f "$src" ] || continue
      [ -f "$dst" ] && cmp -s "$src" "$dst" && [ ! "$src" -nt "$dst" ] && continue
      mkdir -p "$(dirname "$dst")"
      cp -p "$src" "$dst.tmp" && mv "$dst.tmp" "$dst"
      # The copy keeps FROM's modification time (cp -p), so it is out of date when FROM's
      # file is (a newer program), but no older than TO's parameter files, which are the
      # same bytes and may have just been written by TO's plan.
      for f in "$to/params/prepare-$prep.yaml" "$to/params/equilibrate.yaml" "$to/params/overload-${kind#response-}.yaml"; do
        [ -f "$f" ] || continue
        [ "$f" -nt "$dst" ] && touch -r "$f" "$dst"
      done
      copied=$((copied + 1))
    done
  done
  echo "share-artifacts: $prep: $copied files copied from $from to $to"
done
