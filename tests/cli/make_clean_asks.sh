#!/usr/bin/env bash
# make clean removes a run folder only after a yes: y/N on a terminal (through script(1)),
# CONFIRM=1 without one; otherwise it lists what it would remove and exits 2. Nothing to
# remove is exit 0; a make holding the folder's lock stops it.
# usage: make_clean_asks.sh SOURCE_DIR BUILD_DIR
set -u
src=$1 build=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$src"
fail() { echo "FAIL: $*"; exit 1; }
mk() { make -f Makefile.pipeline --no-print-directory WORKFLOW=ci SKIP_BUILD=1 BUILD="$build" RUNS="$dir/runs" "$@"; }
fake_run() { mkdir -p "$dir/runs/ci/rain-like/s01" && echo x > "$dir/runs/ci/rain-like/s01/deposit.h5"; }
on_terminal() {  # on_terminal ANSWER MAKE_ARGS...: make clean with a terminal, ANSWER typed
  local answer=$1; shift
  echo "$answer" | script -qec "make -f Makefile.pipeline --no-print-directory WORKFLOW=ci SKIP_BUILD=1 BUILD=$build RUNS=$dir/runs $*" /dev/null
}

fake_run
out=$(mk clean < /dev/null 2>&1); code=$?
echo "$out"
[ "$code" = 2 ] || fail "no terminal, no CONFIRM: exit $code, expected 2"
[ -f "$dir/runs/ci/rain-like/s01/deposit.h5" ] || fail "no terminal, no CONFIRM: the folder was removed"
grep -q "would remove $dir/runs/ci (1 files" <<<"$out" || fail "no list of what it would remove"
grep -qF "make -f Makefile.pipeline clean WORKFLOW=ci RUNS=$dir/runs CONFIRM=1" <<<"$out" || fail "no command with CONFIRM=1"

out=$(mk clean CONFIRM=yes < /dev/null 2>&1); code=$?
[ "$code" = 2 ] && grep -q "CONFIRM=yes: expected CONFIRM=1" <<<"$out" || fail "CONFIRM=yes: exit $code: $out"

if command -v script > /dev/null; then
  out=$(on_terminal n clean 2>&1); echo "$out"
  grep -q "remove $dir/runs/ci (1 files.*\[y/N\]" <<<"$out" || fail "terminal: no question"
  [ -d "$dir/runs/ci" ] || fail "terminal, answer n: the folder was removed"
  out=$(on_terminal y clean 2>&1); echo "$out"
  [ ! -d "$dir/runs/ci" ] || fail "terminal, answer y: the folder is still there"
  fake_run
fi

# A make holding the lock of the folder (scripts/one-make.sh) keeps it.
scripts/one-make.sh "$dir/runs/.ci.lock" sleep 5 & holder=$!
sleep 0.5
out=$(mk clean CONFIRM=1 < /dev/null 2>&1); code=$?
kill "$holder" 2> /dev/null; wait "$holder" 2> /dev/null
[ "$code" = 2 ] && grep -q "a make is running on" <<<"$out" || fail "locked: exit $code: $out"
[ -d "$dir/runs/ci" ] || fail "locked: the folder was removed"

out=$(mk clean CONFIRM=1 < /dev/null 2>&1); code=$?
echo "$out"
[ "$code" = 0 ] && [ ! -d "$dir/runs/ci" ] || fail "CONFIRM=1: exit $code, folder present: $( [ -d "$dir/runs/ci" ] && echo yes)"
out=$(mk clean < /dev/null 2>&1); code=$?
echo "$out"
[ "$code" = 0 ] && grep -q "nothing to remove" <<<"$out" || fail "nothing to remove: exit $code"
echo ok
