#!/usr/bin/env bash
# The dependency rules of docs/architecture.md against the code: for every module of lib/,
# every library its CMakeLists.txt links and every `#include "<module>/..."` of its sources
# names itself or a module the rules let it reach (directly or through the modules they
# allow it), so no arrow points upwards and there is no cycle; nothing in lib/ includes
# stages/. The table below is the rules' list, module by module.
# usage: dependency_rules.sh SOURCE_DIR
set -euo pipefail
cd "$1"
declare -A allowed=(
  [core]=""
  [artifact]="core"
  [stage]="core"
  [pipeline]="core"
  [analysis]="core"
  [dem]="core"
  [prep]="dem core"
  [equilibrium]="dem analysis artifact core"
  [response]="equilibrium dem core"
  [formats]="response analysis prep dem artifact core"
  [report]="formats core"
  [crosscheck]="dem core"
)
# Helper targets that belong to a module or to the build, not to the rules.
helpers="gsr_program_version gsr_schemas"
reach() {  # the modules reachable from module $1 through the allowed edges
  local seen=" $1 " todo=$1 m d
  while [ -n "$todo" ]; do
    set -- $todo; m=$1; shift; todo="$*"
    for d in ${allowed[$m]}; do
      case $seen in *" $d "*) ;; *) seen="$seen$d "; todo="$todo $d";; esac
    done
  done
  echo "$seen"
}
fail=0 checked=0
for dir in lib/*/; do
  m=$(basename "$dir")
  [ -v "allowed[$m]" ] || { echo "lib/$m: a module the rules do not list (add it to docs/architecture.md and here)" >&2; fail=1; continue; }
  r=$(reach "$m")
  for lib in $(grep -ho 'gsr_[a-z_]*' "$dir/CMakeLists.txt" | sort -u); do
    case " $helpers gsr_$m " in *" $lib "*) continue;; esac
    case $r in *" ${lib#gsr_} "*) checked=$((checked + 1));;
      *) echo "lib/$m/CMakeLists.txt links $lib, which $m may not reach (rules: $m -> ${allowed[$m]:-nothing})" >&2; fail=1;; esac
  done
  while IFS=: read -r file inc; do
    used=${inc#\#include \"}; used=${used%%/*}
    [ "$used" = gsr ] && continue   # the generated version header (gsr/program_version.hpp)
    [ -d "lib/$used" ] || continue
    case $r in *" $used "*) checked=$((checked + 1));;
      *) echo "$file includes $used/, which $m may not reach (rules: $m -> ${allowed[$m]:-nothing})" >&2; fail=1;; esac
  done < <(grep -Ho '#include "[a-z_]*/' "$dir"*.hpp "$dir"*.cpp "$dir"*.inc 2>/dev/null || true)
done
if grep -rlE '#include "(\.\./)*stages/' lib > /dev/null; then echo "lib/ includes stages/" >&2; fail=1; fi
[ $fail = 0 ] && echo "dependency_rules: $checked links and includes within the rules"
exit $fail
