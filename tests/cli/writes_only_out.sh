#!/usr/bin/env bash
# Nothing a stage does lands outside its outputs: the whole ci study (report, every
# figure and the load-angle sweep) runs with every stage command under strace (trace_writes.sh as RUN=), which fails
# the command, and so make, if a stage creates, writes, renames or removes any other path.
# Every kind of stage must have been traced.
# usage: writes_only_out.sh SOURCE_DIR BUILD_DIR
set -eu
src=$1 build=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$src"
make -f Makefile.pipeline --no-print-directory WORKFLOW=ci SKIP_BUILD=1 BUILD="$build" RUNS="$dir/runs" \
  RUN="$src/tests/cli/trace_writes.sh $dir/traces" study -j2 > "$dir/make.log" 2>&1 ||
  { grep -E "trace_writes|rror" "$dir/make.log" | head -20; echo "FAIL: the traced ci run failed"; exit 1; }
for stage in plan prepare equilibrate overload coarse-grain elastic-fit packing-summary profile-table \
             response-summary report angle-table network-stiffness stiffness-table; do
  n=$(grep -c "^$stage:" "$dir/traces/commands" || true)
  [ "$n" -gt 0 ] || { echo "FAIL: no $stage command was traced"; exit 1; }
  echo "$stage: $n commands traced, $(awk -v s="$stage:" '$1 == s {w += $2} END {print w}' "$dir/traces/commands") paths written, all inside their outputs"
done
echo ok
