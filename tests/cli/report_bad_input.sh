#!/usr/bin/env bash
# report refuses inputs that do not fit together (exit 2, nothing written): a profile given
# where the fit belongs, profiles without their fit, an artifact of another kind.
# usage: report_bad_input.sh SOURCE_DIR BUILD_DIR
set -eu
source "$(dirname "$0")/ci_run_setup.sh" "$1" "$2"
R=$run
expect() {  # CODE PATTERN -- ARGS of report
  local want=$1 pattern=$2; shift 3
  set +e; out=$("$build/bin/report" --params "$R/params/report.yaml" --out "$dir/r.md" "$@" 2>&1); got=$?; set -e
  echo "$out" | tail -1
  [ "$got" = "$want" ] || { echo "FAIL: exit $got, expected $want"; exit 1; }
  grep -Eq -- "$pattern" <<<"$out" || { echo "FAIL: no /$pattern/"; exit 1; }
  [ ! -e "$dir/r.md" ] || { echo "FAIL: output written"; exit 1; }
}
P="$R/rain-like/s01/packing.h5 $R/rain-like/profile-0deg.h5 $R/rain-like/profile-45deg.h5"
expect 2 "a second profile of the same preparation and direction" -- --in $P "$R/rain-like/profile-0deg.h5"
expect 2 "profiles without a fit \(got rain-like" -- --in $P
expect 2 "not an input of the report \(got 'gsr.response'" -- --in $P "$R/rain-like/fit.h5" "$R/rain-like/s01/response-0deg.h5"
echo ok
