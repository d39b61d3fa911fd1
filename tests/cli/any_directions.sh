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
# Report rows in the order of the angles; the GG / RL verdicts only at the paper's directions.
rows=$(grep -o '^| max abs(h sigma_xz / F0), [-0-9]* deg, mean profile | rain-like |' "$run/report.md")
expected='| max abs(h sigma_xz / F0), -30 deg, mean profile | rain-like |
| max abs(h sigma_xz / F0), 0 deg, mean profile | rain-like |
| max abs(h sigma_xz / F0), 60 deg, mean profile | rain-like |'
[ "$rows" = "$expected" ] || fail "peak rows: $rows"
claims=$(grep -o '^| [-0-9]* deg | [a-z]* maximum of the [a-z ]*' "$run/report.md" | cut -d'|' -f2 | sort -u | tr -d ' ')
[ "$claims" = "0deg" ] || fail "GG/RL verdicts at: $claims (expected the paper's 0 deg only)"
# One panel per direction in each profile figure, titled by its angle.
for fig in figure8 figure9 figure10 figure11; do
  for title in 'vertical F' 'F.*at -30' 'F.*at 60'; do
    grep -q "$title" "$run/$fig.svg" || fail "$fig.svg has no panel '$title'"
  done
done
grep -q 'loads at -30, 0 and 60 degrees' "$run/report.md" || fail "the figure caption does not name the directions"
echo ok
