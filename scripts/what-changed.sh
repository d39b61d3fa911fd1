#!/usr/bin/env bash
# A dry run of a workflow edit (make -f Makefile.pipeline what-changed WORKFLOW=W): plans
# the workflow file into a temporary folder, compares its parameter files with those of
# runs/W/params key by key, and lists the stage commands make would run for TARGET if
# the run were made now -- without writing anything in runs/W.
# usage: scripts/what-changed.sh WORKFLOW RUNS BIN_DIR TARGET MAKE_ARGS...
#   (the run folder is RUNS/WORKFLOW; MAKE_ARGS are passed to the make -n that lists stages;
#   the workflow file is $WORKFLOW_FILE, by default workflows/WORKFLOW.yaml; $PLAN_OPTIONS
#   are options of the plan, shell-quoted)
set -euo pipefail
workflow=$1 runs=$2 bin=$3 target=$4
shift 4
run_dir=$runs/$workflow
# TARGET must be a goal with a DAG (dag-TARGET in make's own database).
goals=$({ make -f Makefile.pipeline -pRrq WORKFLOW="$workflow" RUNS="$runs" SKIP_BUILD=1 : 2>/dev/null || true; } |
  sed -n 's/^dag-\([a-z0-9-]*\):.*/\1/p' | LC_ALL=C sort -u | tr '\n' ' ')
if ! grep -qw -- "$target" <<<"$goals"; then
  # shellcheck disable=SC2086  # the goals are words
  near=$("$(dirname "$0")/nearest-name.sh" "$target" $goals)
  echo "what-changed: '$target' is not a goal with stages${near:+; did you mean TARGET=$near?} (goals: ${goals% })" >&2
  exit 2
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The run's subset record goes along, so that the plan there rewrites it as it would here.
new_plan=$tmp/$workflow
mkdir -p "$new_plan"
[ ! -f "$run_dir/subset.txt" ] || cp -p "$run_dir/subset.txt" "$new_plan/subset.txt"
# PLAN_OPTIONS: make's SAMPLES=, PREPARATIONS=, DIRECTIONS=, SET= as plan options (quoted).
eval "plan_options=(${PLAN_OPTIONS:-})"
"$bin/plan" --params "${WORKFLOW_FILE:-workflows/$workflow.yaml}" --out "$new_plan" --log-level warn "${plan_options[@]}"
mk_n() { make -f Makefile.pipeline --no-print-directory -n WORKFLOW="$workflow" "$@" "dag-$target" 2>/dev/null || true; }

# Each key of a canonical parameter file as "section.key: value", one per line.
flat() {
  awk '/^ *#/ || !NF {next}
       { match($0, /^ */); level = RLENGTH / 2
         key = $0; sub(/^ */, "", key); value = key; sub(/:.*/, "", key)
         sub(/^[^:]*: ?/, "", value)
         path[level] = key; full = path[0]; for (i = 1; i <= level; ++i) full = full "." path[i]
         if (value != "") print full ": " value }' "$1" | LC_ALL=C sort
}

changed=() fresh=
if [ ! -f "$run_dir/plan.mk" ]; then
  echo "what-changed: $run_dir has no run yet: every stage of '$target' would run"
  fresh=1
else
  for new in "$new_plan"/params/*.yaml; do
    name=$(basename "$new")
    old=$run_dir/params/$name
    if [ ! -f "$old" ]; then
      echo "new parameter file: $name"
      fresh=1
      continue
    fi
    cmp -s "$old" "$new" && continue
    changed+=("$old")
    echo "$name:"
    LC_ALL=C join -t '|' -a 1 -a 2 -e '(absent)' -o 0,1.2,2.2 \
      <(flat "$old" | sed 's/: /|/') <(flat "$new" | sed 's/: /|/') |
      awk -F'|' '$2 != $3 {printf "  %s: %s -> %s\n", $1, $2, $3}'
  done
  cmp -s "$run_dir/plan.mk" "$new_plan/plan.mk" || echo "the DAG itself changes (samples, preparations or directions)"
  # A changed subset record (or a new one) is newer than every aggregate: make reruns them.
  if [ -f "$new_plan/subset.txt" ] && ! cmp -s "$run_dir/subset.txt" "$new_plan/subset.txt"; then
    set -- "$@" SUBSET_RECORD="$new_plan/subset.txt"
  fi
  [ ${#changed[@]} -gt 0 ] || ! cmp -s "$run_dir/plan.mk" "$new_plan/plan.mk" ||
    echo "no parameter changes; stages out of date for other reasons (missing files, newer executables):"
fi
if [ -n "$fresh" ]; then
  listing=$(mk_n RUNS="$tmp" "$@")  # the plan made in the temporary folder, nothing done there
else
  what_if=()
  for f in "${changed[@]}"; do what_if+=("-W" "$f"); done
  listing=$(mk_n RUNS="$runs" PLAN_MK="$new_plan/plan.mk" "${what_if[@]}" "$@")
fi
# A recipe continued over lines (the report's) is one command.
listing=$(sed -e ':a' -e '/\\$/N; s/\\\n//; ta' <<<"$listing")
commands=$(grep -E "$bin/[a-z-]+ " <<<"$listing" |
  sed -E -e "s#.*$bin/([a-z-]+) .*--(out|figure7) ([^ ]+).*#\1 \3#; t" -e "s#.*$bin/([a-z-]+) .*> ([^ ]+)\.tmp.*#\1 \2#" || true)
if [ -z "$commands" ]; then
  echo "make would run no stage for '$target'"
  exit 0
fi
echo "make would run $(wc -l <<<"$commands") stage commands for '$target':"
awk '{n[$1]++} END {for (s in n) printf "  %-17s %d\n", s, n[s]}' <<<"$commands" | LC_ALL=C sort
echo "(one line each: make -f Makefile.pipeline what-changed ... VERBOSE=1)"
[ -z "${VERBOSE:-}" ] || sed 's/^/    /' <<<"$commands"
