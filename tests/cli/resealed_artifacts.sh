#!/usr/bin/env bash
# Artifacts edited with their checksums recomputed ("resealed") so that only their values
# are wrong: the stage that consumes each one refuses it (exit 2) naming the file, the
# dataset or attribute and the value, and writes nothing. The artifacts are those of a
# fresh ci run.
# usage: resealed_artifacts.sh SOURCE_DIR BUILD_DIR RESEAL_ARTIFACT
set -eu
source "$(dirname "$0")/ci_run_setup.sh" "$1" "$2"
reseal=$3
R=$run
P=$R/params
B=$build/bin
cases=0
# refuse ARTIFACT NAME INDEX VALUE PATTERN -- STAGE ARGS (the edited copy replaces @)
refuse() {
  local src=$1 name=$2 index=$3 value=$4 pattern=$5; shift 6
  local bad=$dir/bad-$cases.h5 out=$dir/out-$cases
  "$reseal" "$src" "$bad" "$name" "$index" "$value"
  local args=() a
  for a in "$@"; do [ "$a" = @ ] && args+=("$bad") || args+=("$a"); done
  set +e; msg=$("${args[@]}" --out "$out" 2>&1); got=$?; set -e
  echo "$name = $value: $(tail -1 <<<"$msg")"
  [ "$got" = 2 ] || { echo "FAIL: exit $got, expected 2"; exit 1; }
  grep -Fq -- "$bad" <<<"$msg" || { echo "FAIL: the message does not name the file"; exit 1; }
  grep -Eq -- "$pattern" <<<"$msg" || { echo "FAIL: no /$pattern/"; exit 1; }
  [ ! -e "$out" ] || { echo "FAIL: output written"; exit 1; }
  cases=$((cases + 1))
}
dep=$R/grain-by-grain/s01/deposit.h5
pk=$R/grain-by-grain/s01/packing.h5
rs=$R/grain-by-grain/s01/response-0deg.h5
pr0=$R/grain-by-grain/profile-0deg.h5
pr45=$R/grain-by-grain/profile-45deg.h5
fit=$R/grain-by-grain/fit.h5
EQ=("$B/equilibrate" --params "$P/equilibrate.yaml" --in @)
refuse "$dep" engine/radius 5 -0.5 "dataset 'engine/radius' element 5.*-0.5.*> 0" -- "${EQ[@]}"
refuse "$dep" engine/radius 5 nan "dataset 'engine/radius' element 5.*nan" -- "${EQ[@]}"
refuse "$dep" engine/fixed 0 7 "dataset 'engine/fixed' element 0.*7.*0 or 1" -- "${EQ[@]}"
refuse "$dep" engine/y 40 inf "dataset 'engine/y' element 40.*inf.*finite" -- "${EQ[@]}"
refuse "$dep" engine/pairs/touching 0 2 "dataset 'engine/pairs/touching'" -- "${EQ[@]}"
refuse "$dep" engine/scalars 0 0 "dataset 'engine/scalars' element 0" -- "${EQ[@]}"
refuse "$dep" preparation 0 ../../x "preparation.*'../../x'" -- "${EQ[@]}"
OV=("$B/overload" --params "$P/overload-0deg.yaml" --in @)
refuse "$pk" microstructure/h 0 nan "dataset 'microstructure/h' element 0.*nan" -- "${OV[@]}"
refuse "$pk" engine/radius 0 0 "dataset 'engine/radius' element 0" -- "${OV[@]}"
CG=("$B/coarse-grain" --params "$P/coarse-grain.yaml" --in @ "$R/grain-by-grain/s02/response-0deg.h5")
refuse "$rs" width 0 0 "attribute 'width'.*> 0" -- "${CG[@]}"
refuse "$rs" width 0 -91 "attribute 'width'.*-91" -- "${CG[@]}"
refuse "$rs" width 0 nan "attribute 'width'.*nan" -- "${CG[@]}"
refuse "$rs" force 0 0 "attribute 'force'" -- "${CG[@]}"
refuse "$rs" mean_diameter 0 -1 "attribute 'mean_diameter'" -- "${CG[@]}"
refuse "$rs" response/delta_fx 3 nan "dataset 'response/delta_fx' element 3" -- "${CG[@]}"
refuse "$rs" direction_deg 0 400 "attribute 'direction_deg'.*400.*angle" -- "${CG[@]}"
refuse "$rs" load_points/linear 0 3 "dataset 'load_points/linear'" -- "${CG[@]}"
EF=("$B/elastic-fit" --params "$P/elastic-fit.yaml" --in @ "$pr45")
refuse "$pr0" layer_thickness 0 nan "attribute 'layer_thickness'" -- "${EF[@]}"
refuse "$pr0" window 0 0 "attribute 'window'" -- "${EF[@]}"
refuse "$pr0" profile/sigma_xz 10 inf "dataset 'profile/sigma_xz' element 10" -- "${EF[@]}"
refuse "$pr0" profile/se_samples_zz 2 -1 "dataset 'profile/se_samples_zz' element 2.*>= 0" -- "${EF[@]}"
RP=("$B/report" --params "$P/report.yaml" --in "$R/grain-by-grain/s01/packing.h5" "$pr0" "$pr45" @)
refuse "$fit" nu_joint 0 nan "attribute 'nu_joint'.*nan.*Poisson" -- "${RP[@]}"
refuse "$fit" nu_joint 0 5 "attribute 'nu_joint'.*5.*\[-1, 0.5\]" -- "${RP[@]}"
refuse "$fit" nu_vertical_se_curvature 0 -0.1 "attribute 'nu_vertical_se_curvature'" -- "${RP[@]}"
refuse "$fit" nu_joint_at_bound 0 7 "attribute 'nu_joint_at_bound'.*0 or 1" -- "${RP[@]}"
refuse "$fit" orthotropic_c55_over_c33 0 -0.2 "attribute 'orthotropic_c55_over_c33'.*-0.2.*> 0" -- "${RP[@]}"
echo "ok: $cases resealed artifacts refused"
