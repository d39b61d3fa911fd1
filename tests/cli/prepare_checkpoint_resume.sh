#!/usr/bin/env bash
# A grain-by-grain deposition killed mid-run goes on from its checkpoint and gives the
# deposit of a run never interrupted: quick's sample 1 (held grains, N = 900), prepare with
# a checkpoint after every grain, killed (SIGKILL) a second after its first checkpoint;
# run again, it says it resumes, its deposit's content is golden/quick's, and the
# checkpoint is gone.
# usage: prepare_checkpoint_resume.sh SOURCE_DIR BUILD_DIR
set -u
src=$1 bin=$2/bin
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$bin/plan" --log-level warn --params "$src/workflows/quick.yaml" --out "$dir/run" || exit 1
p=$dir/run/params/prepare-grain-by-grain.yaml
ck=$dir/s01/deposit.checkpoint.h5 out=$dir/s01/deposit.h5
"$bin/prepare" --params "$p" --sample 1 --out "$out" --checkpoint "$ck" --checkpoint-seconds 0 > "$dir/first.log" 2>&1 &
pid=$!
for _ in $(seq 300); do [ -f "$ck" ] && break; sleep 0.1; done
[ -f "$ck" ] || { echo "FAIL: no checkpoint within 30 s"; cat "$dir/first.log"; exit 1; }
sleep 1
kill -KILL "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
[ ! -e "$out" ] || { echo "FAIL: the deposition ended before it was killed; the test resumes nothing"; exit 1; }
"$bin/artifact-check" --in "$ck" > /dev/null || { echo "FAIL: the checkpoint left by the kill is not a sound artifact"; exit 1; }
"$bin/prepare" --params "$p" --sample 1 --out "$out" --checkpoint "$ck" --checkpoint-seconds 0 > "$dir/second.log" 2>&1 ||
  { echo "FAIL: the resumed run failed"; cat "$dir/second.log"; exit 1; }
grep -o "resuming from the checkpoint .*" "$dir/second.log" | head -1
grep -q "resuming from the checkpoint" "$dir/second.log" || { echo "FAIL: the second run did not resume"; cat "$dir/second.log"; exit 1; }
[ ! -e "$ck" ] || { echo "FAIL: the checkpoint is still there after the deposit was written"; exit 1; }
got=$("$bin/artifact-check" --in "$out" | awk '{print $NF}')
want=$(awk '$2 == "./grain-by-grain/s01/deposit.h5" {print $1}' "$src/golden/quick/CONTENT_SHA256")
echo "content $got, golden $want"
[ -n "$want" ] && [ "$got" = "$want" ] || { echo "FAIL: the resumed deposit is not golden/quick's"; exit 1; }
echo ok
