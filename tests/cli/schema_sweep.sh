#!/usr/bin/env bash
# Edits with consistent checksums ("resealed", tests/cli/reseal_artifact) of the datasets
# and root attributes of every artifact kind of a fresh ci run, each run through every
# stage of the DAG that reads that artifact (found in `make -n`, so a new consumer is
# swept without changing this script). Each (edit, consumer) is
#   refused    exit 2, nothing written, a message naming the file and the edited dataset
#              or attribute; for a value the schema accepts, the consumer's own check may
#              refuse it naming the file and what failed (a packing out of equilibrium)
#   identical  exit 0, every output the same as the unedited run's (artifacts compared by
#              content_sha256, which leaves out the inputs' stamps)
#   in range   exit 0, other outputs, from a value edit the schema accepts (NaN where
#              NaN means "not available", a negative force, zero, a huge finite number)
#   stopped    exit 1, nothing written, from a value edit the schema accepts, with the
#              engine's own message: a blow-up (a density of 1e300) or no equilibrium
#              within the step limit (friction 0): what a workflow with such parameters does
#   bad        anything else: a crash, another exit code, a refusal that does not name
#              the file (or, for an edit the schema refuses, the edited name), or a
#              reshaped, retyped or deleted dataset accepted with other outputs
# and the table (kind x consumer x edit) is printed; exit 1 when any is bad.
# usage: schema_sweep.sh SOURCE_DIR BUILD_DIR RESEAL_ARTIFACT [STRIDE]
#   STRIDE k: every k-th dataset and attribute of each kind, every 4k-th of the fit-sweep
#   (1 = all of them)
set -u
reseal=$3
stride=${4:-1}
source "$(dirname "$0")/ci_run_setup.sh" "$1" "$2"
bin=$build/bin

# The DAG's stage commands, continuation lines joined.
make -f Makefile.pipeline --no-print-directory -n -B WORKFLOW=ci SKIP_BUILD=1 BUILD="$build" RUNS="$dir/runs" study \
  2>/dev/null | sed -e ':a' -e '/\\$/N; s/\\\n//; ta' | grep -o "$bin/[a-z-]* .*" | sed -E 's/ (>|&&|\|\|).*//' |
  sort -u > "$dir/commands"

# consumers FILE: the first DAG command of each stage that reads FILE, one per line (the
# others run the same stage with other parameters; the stage that writes it is none).
consumers() {
  local file=$1 seen=" "
  grep -F -- " $file" "$dir/commands" | while read -r line; do
    local words=() w prev="" hit=0 stage=${line%% *}
    read -ra words <<< "$line"
    for w in "${words[@]}"; do  # an input, not the command that writes FILE (--out FILE)
      [ "$w" = "$file" ] && [ "$prev" != --out ] && hit=1
      prev=$w
    done
    [ $hit = 1 ] && [[ $seen != *" $stage "* ]] && { echo "$line"; seen="$seen$stage "; }
  done
}
run_consumer() {  # run_consumer LINE FILE EDITED OUT -> exit code; stdout+stderr in OUT/log
  local line=$1 file=$2 edited=$3 out=$4 words=() args=() w prev=""
  read -ra words <<< "$line"
  for w in "${words[@]}"; do
    case $prev in
      --out) w=$out/out ;;
      --html) w=$out/html ;;
      --figure7) w=$out/figure7 ;;
    esac
    [ "$w" = "$file" ] && w=$edited
    args+=("$w")
    prev=$w
  done
  mkdir -p "$out"
  timeout 120 "${args[@]}" > "$out/stdout" 2> "$out/stderr"
}
# An artifact's contents: its content_sha256 (which leaves out the inputs' stamps, so an
# edit that changes nothing gives the same); any other file: its bytes.
contents() {
  case $1 in
    *.h5|*/out) h5dump -a content_sha256 "$1" 2>/dev/null | grep -o '"[0-9a-f]\{64\}"' || cat "$1" ;;
    *) cat "$1" ;;
  esac
}
same_outputs() {  # same_outputs A B: stdout and every file written
  cmp -s "$1/stdout" "$2/stdout" || return 1
  local f rel
  for f in out html figure7; do
    [ -e "$1/$f" ] || [ -e "$2/$f" ] || continue
    [ -e "$1/$f" ] && [ -e "$2/$f" ] || return 1
    if [ -d "$1/$f" ]; then
      diff -rq "$1/$f" "$2/$f" > /dev/null 2>&1 || return 1
    else
      [ "$(contents "$1/$f")" = "$(contents "$2/$f")" ] || return 1
    fi
  done
}

kinds="rain-like/s01/deposit.h5 rain-like/s01/packing.h5 rain-like/s01/response-0deg.h5 rain-like/profile-0deg.h5
       rain-like/fit.h5 rain-like/fit-sweep.h5 rain-like/s01/stiffness.h5"
provenance=" format format_version stage program_version parameters parameters_sha256 seed input_sha256sums content_sha256 "
value_edits="nan inf -1 0 1e300"
shape_edits="empty shorter longer doubled rank retype delete"
printf '%-26s %-18s %-6s %8s %10s %9s %8s %4s\n' kind consumer edit refused identical "in range" stopped bad > "$dir/table"
bad_total=0 runs=0
for kind in $kinds; do
  file=$run/$kind
  mapfile -t lines < <(consumers "$file")
  [ ${#lines[@]} -gt 0 ] || { echo "FAIL: no consumer of $kind in the DAG"; exit 1; }
  # The unedited outputs of each consumer.
  rm -rf "$dir"/base-*
  for c in "${!lines[@]}"; do
    run_consumer "${lines[$c]}" "$file" "$file" "$dir/base-$c" || { echo "FAIL: $kind: consumer fails on the unedited file: ${lines[$c]}"; cat "$dir/base-$c/stderr"; exit 1; }
  done
  # The fit-sweep repeats the fit's groups once per direction, and its one consumer reads
  # every artifact of the sweep: a sample of it (4 x STRIDE) unless every edit is asked for.
  kind_stride=$stride
  [ "$kind" = rain-like/fit-sweep.h5 ] && [ "$stride" -gt 1 ] && kind_stride=$((4 * stride))
  datasets=$(h5ls -r "$file" | awk '$2 == "Dataset" {print substr($1, 2)}' | awk -v s="$kind_stride" 'NR % s == 0')
  attributes=$(h5dump -H -A "$file" | awk '/^   ATTRIBUTE/ {gsub(/"/, "", $2); print $2}' | grep -vxF -f <(tr ' ' '\n' <<< "$provenance" | grep .) | awk -v s="$kind_stride" 'NR % s == 0')
  declare -A counts=()
  edits=()
  for d in $datasets; do
    for v in $value_edits; do edits+=("$d|value|0 $v"); done
    for e in $shape_edits; do edits+=("$d|shape|$e"); done
  done
  for a in $attributes; do
    for v in nan -1 0 1e300; do edits+=("$a|value|0 $v"); done
    for e in retype delete; do edits+=("$a|shape|$e"); done
  done
  for edit in "${edits[@]}"; do
    IFS='|' read -r name class how <<< "$edit"
    edited=$dir/edited.h5
    rm -f "$edited"
    # shellcheck disable=SC2086
    "$reseal" "$file" "$edited" "$name" $how > /dev/null 2>&1 || continue  # an edit the dataset cannot take
    label=${how#0 }
    accepted_by_schema=0
    "$bin/artifact-check" --in "$edited" > /dev/null 2>&1 && accepted_by_schema=1
    for c in "${!lines[@]}"; do
      consumer=$(basename "${lines[$c]%% *}")
      rm -rf "$dir/try"
      run_consumer "${lines[$c]}" "$file" "$edited" "$dir/try"
      code=$?
      runs=$((runs + 1))
      msg=$(cat "$dir/try/stderr")
      verdict=bad
      written=0  # an output file, or an output folder with something in it
      if [ -d "$dir/try/out" ]; then [ -n "$(ls -A "$dir/try/out")" ] && written=1
      elif [ -e "$dir/try/out" ]; then written=1; fi
      names_file=0 names_it=0
      grep -Fq -- "$edited" <<< "$msg" && names_file=1
      grep -Fq -- "$name" <<< "$msg" && names_it=1
      in_range=0
      [ "$class" = value ] && [ $accepted_by_schema = 1 ] && in_range=1
      if [ $code = 2 ] && [ $written = 0 ] && [ $names_file = 1 ] && { [ $names_it = 1 ] || [ $in_range = 1 ]; }; then
        verdict=refused
      elif [ $code = 0 ] && same_outputs "$dir/base-$c" "$dir/try"; then
        verdict=identical
      elif [ $code = 0 ] && [ $in_range = 1 ]; then
        verdict=inrange
      elif [ $code = 1 ] && [ $written = 0 ] && [ $in_range = 1 ] &&
           grep -Eq 'internal error: .*(blow-up|no equilibrium within)' <<< "$msg"; then
        verdict=stopped
      fi
      if [ $verdict = bad ]; then
        bad_total=$((bad_total + 1))
        echo "BAD: $kind $name $label -> $consumer: exit $code: $(tail -1 <<< "$msg")"
      fi
      key="$consumer|$class"
      counts[$key|$verdict]=$(( ${counts[$key|$verdict]:-0} + 1 ))
      counts[$key]=1
    done
  done
  for key in $(printf '%s\n' "${!counts[@]}" | LC_ALL=C sort); do  # rows in a fixed order
    [[ $key == *\|*\|* ]] && continue
    IFS='|' read -r consumer class <<< "$key"
    printf '%-26s %-18s %-6s %8d %10d %9d %8d %4d\n' "$kind" "$consumer" "$class" "${counts[$key|refused]:-0}" \
      "${counts[$key|identical]:-0}" "${counts[$key|inrange]:-0}" "${counts[$key|stopped]:-0}" "${counts[$key|bad]:-0}" >> "$dir/table"
  done
  unset counts
done
cat "$dir/table"
echo "$runs consumer runs, $bad_total bad (every ${stride}th dataset and attribute of each kind$([ "$stride" -gt 1 ] && echo ", every $((4 * stride))th of the fit-sweep"))"
[ $bad_total = 0 ]
