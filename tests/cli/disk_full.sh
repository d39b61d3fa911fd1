#!/usr/bin/env bash
# A full disk (a 32 KiB tmpfs, mounted as root): every kind of output fails with a
# non-zero exit and a message, leaves no temporary file, and an older file at the
# output's name is left as it was. Kinds: an artifact (equilibrate), a table on standard
# output (packing-summary, as make redirects it), tables in a folder (profile-table), the
# report, a figure (scripts/plot.sh). Skipped (exit 77) where tmpfs cannot be mounted.
# usage: disk_full.sh SOURCE_DIR BUILD_DIR
set -eu
[ "$(id -u)" = 0 ] || { echo "skipped: needs root to mount a tmpfs"; exit 77; }
source "$(dirname "$0")/ci_run_setup.sh" "$1" "$2"
full=$dir/full
mkdir "$full"
mount -t tmpfs -o size=32k tmpfs "$full" 2>/dev/null || { echo "skipped: cannot mount a tmpfs here"; exit 77; }
trap 'umount "$full"; rm -rf "$dir"' EXIT
B=$build/bin R=$run
# Fills the disk but FREE KiB (an artifact needs some room to be created at all, so that the
# disk fills while it is written).
fill() {
  dd if=/dev/zero of="$full/fill" bs=4k 2>/dev/null || true
  [ "$1" = 0 ] || truncate -s "-$1k" "$full/fill"
}
# fails_cleanly NAME FREE PATTERN -- COMMAND: non-zero exit, PATTERN in the message, NAME
# (an older file) unchanged, nothing else left in the tmpfs but the filler.
fails_cleanly() {
  local name=$1 free=$2 pattern=$3; shift 4
  rm -rf "${full:?}"/*
  echo "older" > "$full/$name"
  fill "$free"
  set +e; msg=$("$@" 2>&1); got=$?; set -e
  echo "$name: exit $got: $(grep -v '%' <<<"$msg" | tail -1)"
  [ "$got" != 0 ] || { echo "FAIL: exit 0 on a full disk"; exit 1; }
  grep -Eq -- "$pattern" <<<"$msg" || { echo "FAIL: no /$pattern/"; exit 1; }
  [ "$(cat "$full/$name")" = older ] || { echo "FAIL: the older $name was changed"; exit 1; }
  left=$(cd "$full" && ls -A | grep -v -x -e fill -e "$name" || true)
  [ -z "$left" ] || { echo "FAIL: left behind: $left"; exit 1; }
}
fails_cleanly packing.h5 8 "packing.h5.tmp: .*No space left on device" -- \
  "$B/equilibrate" --log-level warn --params "$R/params/equilibrate.yaml" --in "$R/rain-like/s01/deposit.h5" \
  --out "$full/packing.h5"
# as make's recipe does it (Makefile.pipeline, packings.md)
fails_cleanly packings.md 0 "cannot write the standard output" -- \
  sh -c '"$0" --in "$1" --out "$2" > "$3.tmp" && mv "$3.tmp" "$3" || { rm -f "$3.tmp"; exit 1; }' \
  "$B/packing-summary" "$R/rain-like/s01/packing.h5" "$dir/summary" "$full/packings.md"
fails_cleanly older.dat 0 "cannot write file" -- \
  "$B/profile-table" --in "$R/rain-like/profile-0deg.h5" --out "$full"
fails_cleanly report.md 0 "cannot write" -- \
  "$B/report" --params "$R/params/report.yaml" --in "$R"/*/s0*/packing.h5 "$R"/*/profile-*.h5 "$R"/*/fit.h5 \
  --out "$full/report.md"
fails_cleanly figure6.svg 0 "the SVG is incomplete|the PNG is incomplete|gnuplot failed|no PNG|cannot rename" -- \
  "$src/scripts/plot.sh" "$full/figure6" "$src/scripts/plot-figure6.gp" "dir='$R/summary'"
echo ok
