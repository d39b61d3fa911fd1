#!/usr/bin/env bash
# A deposition and a relaxation killed mid-run go on from their checkpoints and give the
# artifacts of runs never interrupted: quick's grain-by-grain sample 1 (held grains,
# N = 900), prepare and then equilibrate each with a checkpoint at every chance, killed
# (SIGKILL) shortly after their first checkpoint; run again, each says it resumes, the
# deposit's and the packing's contents are golden/quick's, and no checkpoint is left.
# Before that, copies of each checkpoint with one value edited and resealed (checksums
# right, state impossible: another period, step, scheme, bottom line, a disc far outside
# the period) are refused with exit 2 naming the copy, and the real checkpoint is kept.
# usage: checkpoint_resume.sh SOURCE_DIR BUILD_DIR RESEAL_ARTIFACT
set -u
src=$1 bin=$2/bin reseal=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$bin/plan" --log-level warn --params "$src/workflows/quick.yaml" --out "$dir/run" || exit 1
p=$dir/run/params
# killed_and_resumed NAME OUT CHECKPOINT COMMAND...: the command with --checkpoint CHECKPOINT
# --checkpoint-seconds 0, killed after its first checkpoint, then run again to the end.
killed_and_resumed() {
  local name=$1 out=$2 ck=$3; shift 3
  "$@" --out "$out" --checkpoint "$ck" --checkpoint-seconds 0 > "$dir/$name-first.log" 2>&1 &
  local pid=$!
  for _ in $(seq 300); do [ -f "$ck" ] && break; sleep 0.1; done
  [ -f "$ck" ] || { echo "FAIL: $name: no checkpoint within 30 s"; cat "$dir/$name-first.log"; exit 1; }
  sleep 0.5
  kill -KILL "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  [ ! -e "$out" ] || { echo "FAIL: $name ended before it was killed; the test resumes nothing"; exit 1; }
  "$bin/artifact-check" --in "$ck" > /dev/null || { echo "FAIL: $name: the checkpoint left by the kill is not sound"; exit 1; }
  refuses_resealed_edits "$name" "$out" "$ck" "$@"
  "$@" --out "$out" --checkpoint "$ck" > "$dir/$name-second.log" 2>&1 ||
    { echo "FAIL: $name: the resumed run failed"; cat "$dir/$name-second.log"; exit 1; }
  grep -o "resuming from the checkpoint .*" "$dir/$name-second.log" | head -1
  grep -q "resuming from the checkpoint" "$dir/$name-second.log" || { echo "FAIL: $name did not resume"; exit 1; }
  [ ! -e "$ck" ] && [ ! -e "$ck.tmp" ] || { echo "FAIL: $name: a checkpoint is left after the artifact was written"; exit 1; }
  local got want
  got=$("$bin/artifact-check" --in "$out" | awk '{print $NF}')
  want=$(awk -v f="./grain-by-grain/s01/$(basename "$out")" '$2 == f {print $1}' "$src/golden/quick/CONTENT_SHA256")
  echo "$name: content $got, golden $want"
  [ -n "$want" ] && [ "$got" = "$want" ] || { echo "FAIL: $name: the resumed artifact is not golden/quick's"; exit 1; }
}
# refuses_resealed_edits NAME OUT CHECKPOINT COMMAND...: each edit of the checkpoint is refused.
refuses_resealed_edits() {
  local name=$1 out=$2 ck=$3; shift 3
  local edited=$dir/edited.checkpoint.h5 edit rc
  for edit in "engine/scalars 1 1e300" "engine/scalars 0 0.5" "engine/scheme 0 1" "engine/y 0 -3" \
              "engine/radius 0 0.9" "engine/x 100 1e300"; do
    rm -f "$edited"
    # shellcheck disable=SC2086  # the edit is three words
    "$reseal" "$ck" "$edited" $edit > /dev/null || { echo "FAIL: reseal $edit"; exit 1; }
    "$@" --out "$out" --checkpoint "$edited" > "$dir/$name-edited.log" 2>&1
    rc=$?
    if [ "$rc" != 2 ] || ! grep -q "error: $edited: " "$dir/$name-edited.log" || [ -e "$out" ]; then
      echo "FAIL: $name resumed from a checkpoint with $edit: exit $rc (expected 2, naming the file)"
      cat "$dir/$name-edited.log"; exit 1
    fi
  done
  echo "$name: 6 resealed edits of its checkpoint refused (exit 2, naming the file)"
}
s=$dir/s01
killed_and_resumed prepare "$s/deposit.h5" "$s/deposit.checkpoint.h5" \
  "$bin/prepare" --params "$p/prepare-grain-by-grain.yaml" --sample 1
killed_and_resumed equilibrate "$s/packing.h5" "$s/packing.checkpoint.h5" \
  "$bin/equilibrate" --params "$p/equilibrate.yaml" --in "$s/deposit.h5"
echo ok
