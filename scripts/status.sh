#!/usr/bin/env bash
# make status: where a run folder stands, by make's own rules, without running a stage.
# Plans the workflow file into a temporary folder (as what-changed does), then asks make
# (make -n --debug=b over the plan's DAG, the run's parameter files that the plan would
# rewrite taken as changed) which targets it would remake. Per stage kind: done (exists,
# up to date), stale (exists, make would rerun it), missing. The cost of the rest comes
# from the "stage-run: ... after S s" lines of runs/W/logs/ (a target's own log, else the
# mean of its kind and preparation); where there is none it is not estimated.
# usage: scripts/status.sh WORKFLOW RUNS BIN_DIR BUILD
#   (the workflow file is $WORKFLOW_FILE, by default workflows/WORKFLOW.yaml; $PLAN_OPTIONS
#   are options of the plan, shell-quoted: make's SAMPLES=, PREPARATIONS=, DIRECTIONS=, SET=)
set -uo pipefail
workflow=$1 runs=$2 bin=$3 build=$4
shift 4
run_dir=$runs/$workflow
file=${WORKFLOW_FILE:-workflows/$workflow.yaml}
if [ ! -f "$run_dir/plan.mk" ]; then
  echo "status: no run of workflow $workflow in $run_dir yet; make one with: make -f Makefile.pipeline figure9 WORKFLOW=$workflow"
  exit 0
fi
if [ ! -x "$bin/plan" ]; then
  echo "status: no executables in $bin to judge what is stale: build them with 'make -f Makefile.pipeline build'" >&2
  exit 2
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mk() { make -f Makefile.pipeline --no-print-directory WORKFLOW="$workflow" RUNS="$runs" BUILD="$build" SKIP_BUILD=1 "$@"; }

plan_mk=$run_dir/plan.mk what_if=() note=
# The run's subset record goes along, so that the plan there rewrites it as it would here;
# PLAN_OPTIONS: make's SAMPLES=, PREPARATIONS=, DIRECTIONS=, SET= as plan options (quoted).
mkdir -p "$tmp/$workflow"
[ ! -f "$run_dir/subset.txt" ] || cp -p "$run_dir/subset.txt" "$tmp/$workflow/subset.txt"
eval "plan_options=(${PLAN_OPTIONS:-})"
if "$bin/plan" --params "$file" --out "$tmp/$workflow" --log-level warn "${plan_options[@]}" > "$tmp/plan.log" 2>&1; then
  plan_mk=$tmp/$workflow/plan.mk
  # A changed subset record (or a new one) is newer than every aggregate: make reruns them.
  if [ -f "$tmp/$workflow/subset.txt" ] && ! cmp -s "$run_dir/subset.txt" "$tmp/$workflow/subset.txt"; then
    what_if+=(SUBSET_RECORD="$tmp/$workflow/subset.txt")
  fi
  changed=0
  for new in "$tmp/$workflow"/params/*.yaml; do
    old=$run_dir/params/$(basename "$new")
    [ -f "$old" ] || { changed=$((changed + 1)); continue; }
    cmp -s "$old" "$new" || { what_if+=(-W "$old"); changed=$((changed + 1)); }
  done
  cmp -s "$run_dir/plan.mk" "$plan_mk" && [ "$changed" = 0 ] && [ ${#what_if[@]} = 0 ] ||
    note="$file (as planned now$([ -z "${PLAN_VARIABLES:-}" ] || echo " with $PLAN_VARIABLES")) changes $(what="$changed parameter files"; [ "$changed" != 1 ] || what="1 parameter file"; [ "$changed" != 0 ] || what=; cmp -s "$run_dir/plan.mk" "$plan_mk" || what="${what:+$what and }the DAG (samples, preparations or directions)"; echo "${what:-the subset record}") of the last plan: the counts are those of the next run; the keys: make -f Makefile.pipeline what-changed WORKFLOW=$workflow${PLAN_VARIABLES:+ $PLAN_VARIABLES}"
else
  note="$file does not plan ($(grep -m1 -i error "$tmp/plan.log")): the counts are those of the last plan"
fi

# The targets of each kind, from the DAG's own lists (Makefile.pipeline status-targets).
lists=$(mk PLAN_MK="$plan_mk" status-targets) || { echo "status: make status-targets failed" >&2; exit 1; }
all=$(cut -d' ' -f2- <<<"$lists" | tr ' ' '\n' | grep -v '^$')
# -k: a target make cannot make (a parameter file the run folder lacks yet) is missing anyway.
remake=$(mk PLAN_MK="$plan_mk" "${what_if[@]}" -n -k --debug=b $all 2> /dev/null |
  sed -n "s/^ *Must remake target '\(.*\)'\.$/\1/p" | sort -u)

# Seconds of a target's last run, from its log ("" if it has none).
seconds_of() { sed -n 's/^stage-run: .* exit 0 after \([0-9.]*\) s$/\1/p' "$run_dir/logs/${1#"$run_dir"/}.log" 2> /dev/null | tail -1; }
# The group a target's cost is estimated within: its kind and preparation.
group_of() { local rel=${2#"$run_dir"/}; case $rel in */*) echo "$1 ${rel%%/*}" ;; *) echo "$1" ;; esac; }
declare -A sum count
while read -r kind targets; do
  for t in $targets; do
    s=$(seconds_of "$t"); [ -n "$s" ] || continue
    g=$(group_of "$kind" "$t")
    sum[$g]=$(awk -v a="${sum[$g]:-0}" -v b="$s" 'BEGIN {print a + b}'); count[$g]=$(( ${count[$g]:-0} + 1 ))
  done
done <<<"$lists"

echo "status of $run_dir (workflow $workflow; nothing is run)"
[ -z "$note" ] || echo "note: $note"
printf '  %-10s %5s %6s %8s\n' kind done stale missing
todo=0 total=0 own=0 by_mean=0 unknown=()
while read -r kind targets; do
  d=0 s=0 m=0
  for t in $targets; do
    if [ ! -e "$t" ]; then m=$((m + 1))
    elif grep -qxF "$t" <<<"$remake"; then s=$((s + 1))
    else d=$((d + 1)); continue; fi
    todo=$((todo + 1))
    sec=$(seconds_of "$t")
    if [ -n "$sec" ]; then own=$((own + 1))
    else
      g=$(group_of "$kind" "$t")
      if [ -n "${count[$g]:-}" ]; then sec=$(awk -v a="${sum[$g]}" -v n="${count[$g]}" 'BEGIN {print a / n}'); by_mean=$((by_mean + 1))
      else unknown+=("$t"); continue; fi
    fi
    total=$(awk -v a="$total" -v b="$sec" 'BEGIN {print a + b}')
  done
  printf '  %-10s %5d %6d %8d\n' "$kind" "$d" "$s" "$m"
done <<<"$lists"
results=
for r in report.md figure9.svg headline.txt; do [ -e "$run_dir/$r" ] && results="$results $run_dir/$r"; done
echo "results:${results:- none yet}"
if [ "$todo" = 0 ]; then
  echo "to make: nothing; every target of the report is up to date"
  exit 0
fi
echo "to make: $todo targets (make -f Makefile.pipeline report WORKFLOW=$workflow${PLAN_VARIABLES:+ $PLAN_VARIABLES})"
if [ "${#unknown[@]}" = "$todo" ]; then
  echo "cost: not estimated (no timed log of these kinds in $run_dir/logs/)"
else
  line=$(awk -v t="$total" 'BEGIN {printf "%.0f", t}')
  echo "cost: about $line s of stage time summed over $((own + by_mean)) of them, from the logs of $run_dir/logs/ ($own their own last run, $by_mean the mean of their kind and preparation)"
  [ "${#unknown[@]}" = 0 ] || echo "      not estimated: ${#unknown[@]} with no timed log of their kind (figures have none)"
fi
