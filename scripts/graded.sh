#!/usr/bin/env bash
# Graded elasticity (docs/results-graded.md) on a run folder: every packing's stiffness
# profile measured by network-stiffness --bands at several placements of the bands and the
# clamps, and for each placement stiffness-table --bands against the sweep's profiles.
# Writes into OUT, beside the run folder (its golden lists pin what the study makes; these
# are made from its pinned packings and profiles): OUT/<prep>/sNN/bands-<setting>.h5
# (remade when older than the packing or the program), OUT/<setting>.md (the whole table)
# and OUT/graded.md (the first setting's table, then every setting's chi2 summary).
# usage: graded.sh RUNDIR OUT BIN JOBS "PREPARATIONS" "SAMPLES" "SWEEP_DIRECTIONS" "SETTINGS"
#   SETTINGS: bands:clamp:margin ... (clamp and margin in mean diameters), the first the main one.
set -euo pipefail
rundir=$1 out=$2 bin=$3 jobs=$4 preps=$5 samples=$6 dirs=$7 settings=$8
for p in network-stiffness stiffness-table plan; do
  test -x "$bin/$p" || { echo "graded: $bin/$p is missing (make build)" >&2; exit 2; }
done
profiles=""
for p in $preps; do for d in $dirs; do
  f="$rundir/$p/profile-$d.h5"
  test -f "$f" || { echo "graded: $f is missing (make angles WORKFLOW=...)" >&2; exit 2; }
  profiles+=" $f"
done; done
tag_of() { IFS=: read -r b c m <<<"$1"; echo "b${b}-c${c}-m${m}"; }
mkdir -p "$out"
# The measurements not yet made, one command a line, run JOBS at a time.
todo=$(mktemp)
for s in $settings; do
  IFS=: read -r b c m <<<"$s"; tag=$(tag_of "$s")
  for p in $preps; do for n in $samples; do
    in="$rundir/$p/$n/packing.h5" bands="$out/$p/$n/bands-$tag.h5"
    if [ ! -f "$bands" ] || [ "$bands" -ot "$in" ] || [ "$bands" -ot "$bin/network-stiffness" ]; then
      mkdir -p "$out/$p/$n"
      echo "$bin/network-stiffness --in $in --out $bands --bands $b --clamp $c --margin $m" >> "$todo"
    fi
  done; done
done
echo "graded: $(wc -l < "$todo") stiffness profiles to measure"
xargs -P "$jobs" -I{} sh -c '{} 2>> '"$out/network-stiffness.log" < "$todo"
rm -f "$todo"
for s in $settings; do
  tag=$(tag_of "$s") bands=""
  for p in $preps; do for n in $samples; do bands+=" $out/$p/$n/bands-$tag.h5"; done; done
  "$bin/stiffness-table" --bands --in $bands $profiles > "$out/$tag.md.tmp"
  mv "$out/$tag.md.tmp" "$out/$tag.md"
done
main=$(tag_of "${settings%% *}")
{
  echo "Graded elasticity on \`$rundir\`, program $("$bin/plan" --version | head -1): the stiffness profile"
  echo "\`network-stiffness --bands B --clamp C --margin M\` of every packing, the sweep's profiles."
  echo
  echo "## Bands $main"
  echo
  cat "$out/$main.md"
  echo
  echo "## Every placement of the bands and the clamps"
  echo
  echo "chi2 per point over all directions +- the delete-one-sample jackknife error (\`<setting>.md\` beside this"
  echo "file: the whole tables); the stack's top layer C33 / P."
  echo
  echo "| setting | preparation | top layer C33 / P | homogeneous, fitted | homogeneous, height average | graded, mean bands | graded, each sample | graded - height average | graded - fitted |"
  echo "|---|---|---|---|---|---|---|---|---|"
  for s in $settings; do
    tag=$(tag_of "$s")
    awk -v tag="$tag" '
      function trim(v) { gsub(/^ +| +$/, "", v); return v }
      / the stack of the bands. means over / { split($0, w, ","); prep = w[1]; top = "" }
      /^\| [0-9]+ \| [0-9.]+-1\.00 \|/ { top = trim($4) }
      /^\| all \|/ { all = trim($4) " | " trim($5) " | " trim($6) " | " trim($7) }
      /^\| graded, mean bands - homogeneous, height average \|/ { average = trim($3) " (" trim($4) ")" }
      /^\| graded, mean bands - homogeneous, fitted \|/ {
        printf "| %s | %s | %s | %s | %s | %s (%s) |\n", tag, prep, top, all, average, trim($3), trim($4) }
    ' FS='|' "$out/$tag.md"
  done
} > "$out/graded.md.tmp"
mv "$out/graded.md.tmp" "$out/graded.md"
cat "$out/graded.md"
