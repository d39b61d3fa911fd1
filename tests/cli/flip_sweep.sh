#!/usr/bin/env bash
# Flips bytes of an artifact of each kind and reads it, after a good artifact, with
# artifact-check: every flip must give exit 0 (the flip changed nothing the checksums
# cover) or exit 2 (refused with a message), never a crash or an internal error.
# The artifacts are those of a fresh ci run.
# usage: flip_sweep.sh SOURCE_DIR BUILD_DIR FLIPS_PER_KIND
set -u
flips=$3
source "$(dirname "$0")/ci_run_setup.sh" "$1" "$2"
check=$build/bin/artifact-check
good=$run/rain-like/s01/deposit.h5
failed=0
for kind in rain-like/s01/deposit.h5 rain-like/s01/packing.h5 rain-like/s01/response-0deg.h5 \
            rain-like/profile-0deg.h5 rain-like/fit.h5; do
  src=$run/$kind
  size=$(stat -c %s "$src")
  step=$(( size / flips > 0 ? size / flips : 1 ))
  ok=0 refused=0 bad=0
  for ((o = 0; o < size; o += step)); do
    cp "$src" "$dir/x.h5"
    byte=$(od -An -tu1 -j"$o" -N1 "$src" | tr -d ' ')
    printf "\\$(printf '%03o' $(( byte ^ 0x10 )))" | dd of="$dir/x.h5" bs=1 seek="$o" conv=notrunc status=none
    "$check" --in "$good" "$dir/x.h5" > "$dir/log" 2>&1
    code=$?
    case $code in
      0) ok=$((ok + 1)) ;;
      2) refused=$((refused + 1)) ;;
      *) bad=$((bad + 1)); failed=1; echo "  $kind: byte $o flipped: exit $code: $(tail -1 "$dir/log")" ;;
    esac
  done
  echo "$kind ($size bytes, every ${step}th byte): $ok unchanged, $refused refused (exit 2), $bad crashes or internal errors"
done
exit $failed
