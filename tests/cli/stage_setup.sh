# Shared set-up of the stage command-line tests (sourced): a temporary folder with the
# workflow's plan, a packing made by prepare + equilibrate, and `expect`.
#   source stage_setup.sh BIN_DIR WORKFLOW_YAML   -> $bin, $dir (removed on exit), $P
#   make_packing PREPARATION                      -> $dir/deposit.h5, $dir/packing.h5
#   expect CODE PATTERN -- command...             -> fails unless exit CODE and PATTERN in the output
bin=$1 workflow=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$bin/plan" --params "$workflow" --out "$dir/plan" --log-level warn
P=$dir/plan/params
make_packing() {
  "$bin/prepare" --log-level warn --params "$P/prepare-$1.yaml" --sample 1 --out "$dir/deposit.h5"
  "$bin/equilibrate" --log-level warn --params "$P/equilibrate.yaml" --in "$dir/deposit.h5" --out "$dir/packing.h5" 2>/dev/null
}
expect() {
  local want=$1 pattern=$2; shift 3
  set +e; out=$("$@" 2>&1); got=$?; set -e
  echo "$out" | tail -2
  [ "$got" = "$want" ] || { echo "FAIL: exit $got, expected $want"; exit 1; }
  grep -Eq -- "$pattern" <<<"$out" || { echo "FAIL: no /$pattern/"; exit 1; }
}
