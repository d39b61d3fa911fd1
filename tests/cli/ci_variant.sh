# Shared set-up of the tests that run a variant of the ci study (sourced): a temporary
# folder, workflows/ci.yaml with one line replaced, and make on it.
#   source ci_variant.sh SOURCE_DIR BUILD_DIR NAME KEY VALUE
#     -> cwd SOURCE_DIR; $dir (removed on exit); $dir/w.yaml, ci.yaml with its line
#        "KEY: ..." made "KEY: VALUE"; $run = the run folder of workflow NAME
#   mk TARGET [make options]   -> make of the variant (its output is the caller's to keep)
#   fail MESSAGE               -> prints FAIL: MESSAGE, exits 1
src=$1 build=$2 variant=$3 key=$4 value=$5
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$src"
fail() { echo "FAIL: $*"; exit 1; }
sed "s/^$key:.*/$key: $value/" workflows/ci.yaml > "$dir/w.yaml"
grep -qF "$key: $value" "$dir/w.yaml" || fail "no $key line to edit in workflows/ci.yaml"
mk() { make -f Makefile.pipeline --no-print-directory WORKFLOW="$variant" WORKFLOW_FILE="$dir/w.yaml" \
  SKIP_BUILD=1 BUILD="$build" RUNS="$dir/runs" "$@"; }
run=$dir/runs/$variant
