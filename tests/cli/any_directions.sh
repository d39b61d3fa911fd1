#!/usr/bin/env bash
# Load directions are data: the ci study with three of them, one negative and no 45, runs
# end to end (plan, overloads, profiles, fits, tables, figures, report) and every output
# has each direction, in the order of the angles.
# usage: any_directions.sh SOURCE_DIR BUILD_DIR
set -eu
source "$(dirname "$0")/ci_variant.sh" "$1" "$2" dirs load_directions_deg '[60, -30, 0]'
mk report -j2 > "$dir/make.log" 2>&1 || { tail -20 "$dir/make.log"; fail "the three-direction study failed"; }
for prep in rain-like grain-by-grain; do
  for tag in m30deg 0deg 60deg; do
    for f in "$prep/profile-$tag.h5" "profiles/$prep-$tag.dat" "fits/$prep-$tag.dat" "fits/$prep-fit-$tag.dat"; do
      [ -s "$run/$f" ] || fail "no $f"
    done
  done
  grep -q "| nu, -30, 0 and 60 deg jointly | $prep |" "$run/report.md" || fail "no joint-fit row for $prep over the three directions"
done
# Report rows in the order of the angles; the paper's GG/RL value only where the paper has it.
rows=$(grep -o '^| sigma_xz maxima GG / RL, [-0-9]* deg | both | [^|]*|' "$run/report.md")
expected='| sigma_xz maxima GG / RL, -30 deg | both | - |
| sigma_xz maxima GG / RL, 0 deg | both | about 1.1 |
| sigma_xz maxima GG / RL, 60 deg | both | - |'
[ "$rows" = "$expected" ] || fail "GG/RL rows: $rows"
# One panel per direction in each profile figure, titled by its angle.
for fig in figure8 figure9 figure10 figure11; do
  for title in 'vertical F' 'F.*at -30' 'F.*at 60'; do
    grep -q "$title" "$run/$fig.svg" || fail "$fig.svg has no panel '$title'"
  done
done
grep -q 'loads at -30, 0 and 60 degrees' "$run/report.md" || fail "the figure caption does not name the directions"
echo ok
