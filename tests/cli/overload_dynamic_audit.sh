#!/usr/bin/env bash
# The static method with a dynamic audit: the audited load points also run by the dynamic
# method, their difference from the static response and the dynamic path's audit stored
# in dynamic_audit/; the static responses themselves are those of a run without the audit.
# The audit needs the static method and at most load_points_per_sample points.
# usage: overload_dynamic_audit.sh BIN_DIR WORKFLOW_YAML
set -eu
source "$(dirname "$0")/stage_setup.sh" "$1" "$2"
make_packing rain-like
static_params() {  # static method, 3 load points, and $1 appended to the overload section
  sed -e 's/load_points_per_sample: .*/load_points_per_sample: 3/' -e 's/method: .*/method: static/' \
      -e "s/^overload:\$/&$1/" "$P/overload-0deg.yaml"
}
static_params '' > "$dir/plain.yaml"
static_params '\n  dynamic_audit:\n    load_points: 2' > "$dir/audit.yaml"
grep -q "dynamic_audit" "$dir/audit.yaml" || { echo "FAIL: could not add the audit section"; exit 1; }
"$bin/overload" --log-level warn --params "$dir/plain.yaml" --in "$dir/packing.h5" --out "$dir/plain.h5"
log=$("$bin/overload" --params "$dir/audit.yaml" --in "$dir/packing.h5" --out "$dir/audit.h5" 2>&1)
echo "$log" | grep "dynamic audit"
[ "$(echo "$log" | grep -c "dynamic audit of load point")" = 2 ] || { echo "FAIL: not 2 audit lines"; exit 1; }
# Load points 0 and 1 of 3 (spread evenly: k * 3 / 2); a linear one without sliding agrees
# within the spring-path difference of the two methods (docs/speed-accuracy.md: about 1e-5).
echo "$log" | grep -Eq "dynamic audit of load point 0:" && echo "$log" | grep -Eq "dynamic audit of load point 1:" \
  || { echo "FAIL: audited load points are not 0 and 1"; exit 1; }
echo "$log" | grep -E "dynamic audit .*, 0 sliding contacts, linear$" | grep -Eo "by [0-9.e+-]+" | cut -c4- | while read -r d; do
  awk -v d="$d" 'BEGIN { exit !(d < 1e-3) }' || { echo "FAIL: a linear dynamic overload differs by $d"; exit 1; }
done
"$bin/artifact-check" --datasets --in "$dir/audit.h5" > "$dir/audit.lst"
for name in load_point relative_difference linear contacts_made contacts_broken sliding_contacts relaxation_steps; do
  grep -q ":dynamic_audit/$name\$" "$dir/audit.lst" || { echo "FAIL: no dynamic_audit/$name"; exit 1; }
done
# The static results are the same with and without the audit.
only_responses() { sed 's/ [^ ]*:/ /' | grep -E " (response|load_points)/"; }
"$bin/artifact-check" --datasets --in "$dir/plain.h5" | only_responses > "$dir/plain.resp"
only_responses < "$dir/audit.lst" > "$dir/audit.resp"
[ -s "$dir/plain.resp" ] || { echo "FAIL: no response datasets listed"; exit 1; }
diff "$dir/plain.resp" "$dir/audit.resp" || { echo "FAIL: the audit changed the static responses"; exit 1; }
# Refused: an audit with the dynamic method, and more audited points than load points.
expect 2 "overload.dynamic_audit: a dynamic audit needs a static method" -- \
  "$bin/overload" --params <(sed 's/method: static/method: dynamic/' "$dir/audit.yaml") --in "$dir/packing.h5" --out "$dir/x.h5"
expect 2 "overload.dynamic_audit.load_points: more audited load points than load points \(got 4" -- \
  "$bin/overload" --params <(sed 's/    load_points: 2/    load_points: 4/' "$dir/audit.yaml") --in "$dir/packing.h5" --out "$dir/x.h5"
[ ! -e "$dir/x.h5" ] || { echo "FAIL: output written"; exit 1; }
echo ok
