#!/usr/bin/env bash
# The plan rewrites a parameter file only when its content changes, so make reruns
# exactly the stages concerned. usage: plan_rewrites_only_changes.sh PLAN WORKFLOW_YAML
set -eu
plan=$1 workflow=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cp "$workflow" "$dir/w.yaml"  # edited in place below: the same file, as a user edits it
workflow=$dir/w.yaml
"$plan" --params "$workflow" --out "$dir/run" --log-level warn
before=$(cd "$dir/run" && stat -c '%n %Y.%y' params/*.yaml plan.mk)
sleep 1.1
"$plan" --params "$workflow" --out "$dir/run" --log-level warn
after=$(cd "$dir/run" && stat -c '%n %Y.%y' params/*.yaml plan.mk)
[ "$before" = "$after" ] || { echo "FAIL: unchanged workflow rewrote files"; exit 1; }
# A coarse-graining change rewrites coarse-grain.yaml only.
sed -i 's/window_over_mean_diameter: 7.5/window_over_mean_diameter: 5/' "$workflow"
"$plan" --params "$workflow" --out "$dir/run" --log-level info 2> "$dir/log"
cat "$dir/log"
[ "$(grep -c wrote "$dir/log")" = 1 ] && grep -q 'params/coarse-grain.yaml' "$dir/log" || {
  echo "FAIL: expected exactly coarse-grain.yaml to be rewritten"; exit 1; }
# The same workflow planned from another file: the report (which names its file) only.
cp "$workflow" "$dir/copy.yaml"
"$plan" --params "$dir/copy.yaml" --out "$dir/run" --log-level info 2> "$dir/log"
cat "$dir/log"
[ "$(grep -c wrote "$dir/log")" = 1 ] && grep -q 'params/report.yaml (workflow_file: ' "$dir/log" || {
  echo "FAIL: expected exactly report.yaml to be rewritten"; exit 1; }
echo ok
