#!/usr/bin/env bash
# The readers' fuzzers (tests/fuzz/CMakeLists.txt) on the artifacts and parameter files of
# a fresh ci run.
#   run_fuzzers.sh replay SRC BUILD              every committed input once (the test suite)
#   run_fuzzers.sh fuzz SRC BUILD FUZZ_BUILD SECONDS JOBS
#                                                each libFuzzer target SECONDS, JOBS at a time
# BUILD has the stages (for the ci run); in `replay` also the replay executables, in `fuzz`
# FUZZ_BUILD has the libFuzzer ones. `fuzz` prints each target's executions and coverage,
# keeps the inputs it finds new in FUZZ_BUILD/corpus/<target>, and a finding's input in
# FUZZ_BUILD/findings/<target>/ (exit 1): copied to tests/fuzz/corpus/<target>/ it is a
# regression test.
set -euo pipefail
mode=$1 src=$(cd "$2" && pwd) build=$(cd "$3" && pwd)
targets=(fuzz_deposit fuzz_packing fuzz_response fuzz_profile fuzz_fit fuzz_workflow fuzz_stage_params)

source "$src/tests/cli/ci_run_setup.sh" "$src" "$build"   # -> $run, $dir (removed on exit)

# The ci run's artifacts each target edits: both preparations, several directions, both fits.
bases() {
  case $1 in
    fuzz_deposit) echo "$run/rain-like/s01/deposit.h5:$run/grain-by-grain/s01/deposit.h5" ;;
    fuzz_packing) echo "$run/rain-like/s01/packing.h5:$run/grain-by-grain/s01/packing.h5" ;;
    fuzz_response) echo "$run/rain-like/s01/response-0deg.h5:$run/rain-like/s02/response-45deg.h5:$run/grain-by-grain/s01/response-m30deg.h5" ;;
    fuzz_profile) echo "$run/rain-like/profile-0deg.h5:$run/grain-by-grain/profile-45deg.h5" ;;
    fuzz_fit) echo "$run/rain-like/fit.h5:$run/grain-by-grain/fit.h5:$run/rain-like/fit-sweep.h5" ;;
    *) echo "" ;;
  esac
}
# Seed inputs besides the committed ones: the ci run's own YAML files.
seeds() {
  case $1 in
    fuzz_workflow) echo "$src/workflows" ;;
    fuzz_stage_params) echo "$run/params" ;;
    *) echo "" ;;
  esac
}
max_len() { case $1 in fuzz_workflow | fuzz_stage_params) echo 4096 ;; *) echo 256 ;; esac; }

if [ "$mode" = replay ]; then
  for t in "${targets[@]}"; do
    corpus=$src/tests/fuzz/corpus/$t
    [ -d "$corpus" ] || { echo "FAIL: no committed corpus $corpus"; exit 1; }
    # shellcheck disable=SC2046
    out=$(GSR_FUZZ_BASES=$(bases "$t") TMPDIR=$dir "$build/bin/$t" "$corpus" $(seeds "$t") 2>&1) ||
      { echo "$out" | tail -20; echo "FAIL: $t on its corpus"; exit 1; }
    echo "$t: $(echo "$out" | tail -1)"
  done
  echo "PASS: every committed input of ${#targets[@]} fuzz targets read without a finding"
  exit 0
fi

[ "$mode" = fuzz ] || { echo "usage: run_fuzzers.sh replay|fuzz ..." >&2; exit 2; }
fuzz_build=$(cd "$4" && pwd) seconds=$5 jobs=${6:-1}
one_target() {
  local t=$1 work=$fuzz_build/corpus/$1 findings=$fuzz_build/findings/$1/
  mkdir -p "$work" "$findings"
  # shellcheck disable=SC2046
  GSR_FUZZ_BASES=$(bases "$t") TMPDIR=$dir ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$fuzz_build/bin/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="$(max_len "$t")" \
    -print_final_stats=1 -artifact_prefix="$findings" "$work" "$src/tests/fuzz/corpus/$t" $(seeds "$t") \
    > "$fuzz_build/$t.log" 2>&1 || true
  local execs cov found
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$fuzz_build/$t.log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$fuzz_build/$t.log" | tail -1 | cut -d' ' -f2)
  found=$(find "$findings" -type f | wc -l)
  printf '%-18s %9s executions in %ss, coverage %6s edges, corpus %5s, findings %s\n' \
    "$t" "${execs:-?}" "$seconds" "${cov:-?}" "$(find "$work" -type f | wc -l)" "$found"
}
export -f one_target bases seeds max_len
export src run dir fuzz_build seconds
printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'one_target {}'
total=$(find "$fuzz_build/findings" -type f | wc -l)
if [ "$total" -gt 0 ]; then
  find "$fuzz_build/findings" -type f
  echo "FAIL: $total finding(s); logs in $fuzz_build/<target>.log"
  exit 1
fi
echo "PASS: ${#targets[@]} targets, no finding"
