#!/usr/bin/env bash
# The end of the DAG follows the planned preparations: the ci study with grain-by-grain
# only runs end to end (report, figures, the angle sweep) without looking for rain-like
# tables; its report shows the figures it has; figure10 (the rain-like fit figure) is refused with a message and exit 2.
# usage: one_preparation.sh SOURCE_DIR BUILD_DIR
set -eu
source "$(dirname "$0")/ci_variant.sh" "$1" "$2" gg preparations '[grain-by-grain]'
mk study -j2 > "$dir/make.log" 2>&1 || { tail -20 "$dir/make.log"; fail "the grain-by-grain-only study failed"; }
for f in report.md report.html figure6.svg figure9.svg figure11.svg angles.md stiffness.md; do
  [ -s "$run/$f" ] || fail "no $f"
done
[ ! -e "$run/figure10.svg" ] || fail "figure10.svg made without rain-like packings"
# The figures draw the preparation there is, without looking for the other's tables.
! grep -E "Cannot find or open|cannot open" "$dir/make.log" || fail "a figure looked for a table of no planned preparation"
[ ! -d "$run/rain-like" ] || fail "a rain-like folder without rain-like in the plan"
grep -q '!\[figure 11\]' "$run/report.md" || fail "report.md does not show figure 11"
! grep -q '!\[figure 10\]' "$run/report.md" || fail "report.md shows a figure 10 it does not have"
set +e
mk figure10 > "$dir/f10.log" 2>&1
code=$?
set -e
[ $code = 2 ] || fail "make figure10 exited $code, expected 2"
grep -q 'figure10 is the rain-like fit figure; workflow gg plans no rain-like preparation' "$dir/f10.log" ||
  fail "make figure10 does not say why: $(tail -3 "$dir/f10.log")"
echo ok
