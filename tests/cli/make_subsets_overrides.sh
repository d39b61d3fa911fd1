#!/usr/bin/env bash
# SAMPLES=, PREPARATIONS=, DIRECTIONS= and SET= go through the plan: a subset rewrites
# plan.mk and the subset record but no parameter file, and make reruns the aggregates of
# the subset only; back to the whole workflow it reruns them and gets the same contents as
# before. An override rewrites the parameter files it concerns (make reruns what reads
# them), and without it the run goes back. Bad values stop the plan with exit 2 naming them.
# usage: make_subsets_overrides.sh SOURCE_DIR BUILD_DIR
set -u
source "$(dirname "$0")/ci_run_setup.sh" "$1" "$2"
fail() { echo "FAIL: $*"; exit 1; }
mk() { make -f Makefile.pipeline --no-print-directory WORKFLOW=ci SKIP_BUILD=1 BUILD="$build" RUNS="$dir/runs" "$@"; }
# The stage executables make would run for the report after planning with OPTIONS.
would_run() {
  mk plan "$@" > /dev/null 2>&1 || fail "make plan $*"
  mk -n dag-report 2>/dev/null | grep -oE 'bin/[a-z-]+ --params' | sed 's|bin/||; s| --params||' | sort | uniq -c |
    tr -s ' ' | tr '\n' ';'
}
check() {  # check WHAT EXPECTED OPTIONS...
  local what=$1 want=$2; shift 2
  got=$(would_run "$@")
  echo "$what: $got"
  [ "$got" = "$want" ] || fail "$what: expected '$want'"
}
params_state() { (cd "$run/params" && ls -l --time-style=+%s.%N . && cat ./*.yaml) | md5sum; }
content() { "$build/bin/artifact-check" --in "$1" | awk '{print $NF}'; }
gg_profile=$(content "$run/grain-by-grain/profile-45deg.h5") rl_profile=$(content "$run/rain-like/profile-0deg.h5")

subset=(SAMPLES=1 PREPARATIONS=rain-like DIRECTIONS=0)
before=$(params_state)
out=$(mk what-changed TARGET=report "${subset[@]}" 2>&1); echo "$out"
grep -q "the DAG itself changes" <<<"$out" || fail "what-changed does not see the subset"
check "subset" " 1 coarse-grain; 1 elastic-fit; 1 report;" "${subset[@]}"
[ "$(params_state)" = "$before" ] || fail "the subset rewrote parameter files"
grep -qx "PLAN_SAMPLES := s01" "$run/plan.mk" && grep -qx "PLAN_PREPARATIONS := rain-like" "$run/plan.mk" &&
  grep -qx "PLAN_DIRECTIONS := 0deg" "$run/plan.mk" || fail "plan.mk does not list the subset: $(cat "$run/plan.mk")"
mk report "${subset[@]}" > "$dir/subset.log" 2>&1 || { cat "$dir/subset.log"; fail "the subset's report"; }
grep -q "rain-like 0 deg: 2 overloads" "$run/logs/rain-like/profile-0deg.h5.log" || fail "the profile is not of sample 1 alone"
check "same subset again" "" "${subset[@]}"
# SAMPLES=2 is a count: samples 1 and 2, the whole ci workflow.
check "back to the whole workflow" " 4 coarse-grain; 2 elastic-fit; 1 report;" SAMPLES=2
mk report > "$dir/whole.log" 2>&1 || { cat "$dir/whole.log"; fail "the whole report"; }
[ "$(content "$run/rain-like/profile-0deg.h5")" = "$rl_profile" ] && [ "$(content "$run/grain-by-grain/profile-45deg.h5")" = "$gg_profile" ] ||
  fail "back to the whole workflow, the profiles differ from the first run's"
[ "$(params_state)" = "$before" ] || fail "the subsets rewrote parameter files"

# An override: the parameter file it concerns, and what reads it.
set_fit=(SET="elastic_fit.nu_max=0.45 elastic_fit.bootstrap_resamples=10")
check "override of the fit" " 2 elastic-fit; 1 report;" "${set_fit[@]}"
grep -q "^  nu_max: 0.45$" "$run/params/elastic-fit.yaml" && grep -q "^  bootstrap_resamples: 10$" "$run/params/elastic-fit.yaml" ||
  fail "the override is not in params/elastic-fit.yaml"
out=$(mk status "${set_fit[@]}" 2>&1); echo "$out"
grep -qE "^  fits +0 +2 +0$" <<<"$out" || fail "status does not see the override"
mk report "${set_fit[@]}" > /dev/null 2>&1 || fail "the report with the override"
check "without the override" " 2 elastic-fit; 1 report;"
grep -q "^  nu_max: 0.49$" "$run/params/elastic-fit.yaml" || fail "without SET= the parameter file is not back"
check "override of the contact law" " 4 coarse-grain; 2 elastic-fit; 4 equilibrate; 8 overload; 4 prepare; 1 report;" SET=contact.mu=0.4
mk plan > /dev/null 2>&1

# Bad values: exit 2, the option or key named, nothing written.
before=$(params_state)
bad() {  # bad PATTERN MAKE_ARGS...
  local pattern=$1; shift
  out=$(mk plan "$@" 2>&1); code=$?
  echo "$* -> exit $code: $(grep error <<<"$out")"
  [ "$code" = 2 ] && grep -qE -- "$pattern" <<<"$out" || fail "$*: expected exit 2 and /$pattern/"
}
bad "--set contact.mu_typo=1: contact.mu_typo: unknown key .*did you mean 'mu'" SET=contact.mu_typo=1
bad "--set contact.mu=-1: contact.mu: value out of range \(got -1" SET=contact.mu=-1
bad "--set: not a key=value override \(got contact.mu" SET=contact.mu
bad "--samples: sample count out of range \(got 3, expected a count from 1 to 2" SAMPLES=3
bad "--samples: not a sample list \(got 1,x" SAMPLES=1,x
bad "--preparations: not a preparation of workflow ci \(got rain" PREPARATIONS=rain
bad "--directions: not a load direction of workflow ci \(got 30, expected .*: 0 45" DIRECTIONS=30
[ "$(params_state)" = "$before" ] || fail "a refused plan rewrote parameter files"
echo ok
