#!/usr/bin/env bash
# Every path a stage writes (--out, report's --html, response-summary's --figure7, and
# their .tmp temporaries) is compared with what the stage reads (--in, --params, the
# report's --params-dir) by identity, through symlinks: a path that would overwrite an
# input is refused with exit 2 before anything is written, and so is an existing path
# that is not a regular file (a FIFO here; a device node alike). The inputs keep their
# bytes. The artifacts are those of a fresh ci run.
# usage: outputs_never_inputs.sh SOURCE_DIR BUILD_DIR
set -u
source "$(dirname "$0")/ci_run_setup.sh" "$1" "$2"
B=$build/bin R=$run P=$run/params
cases=0 failed=0
# A regular file's bytes; anything else, its kind (reading a FIFO would block).
state() { if [ -f "$1" ] && [ ! -p "$1" ]; then sha256sum < "$1"; else stat -L -c %F "$1"; fi; }
# refused DESCRIPTION PROTECTED_FILE -- COMMAND...
refused() {
  local what=$1 protected=$2; shift 3
  local before after msg code
  before=$(state "$protected")
  msg=$("$@" 2>&1); code=$?
  after=$(state "$protected")
  cases=$((cases + 1))
  if [ $code != 2 ] || [ "$before" != "$after" ]; then
    echo "FAIL: $what: exit $code (expected 2), $( [ "$before" = "$after" ] && echo unchanged || echo CHANGED): $msg"
    failed=1
  else
    echo "ok: $what: $(tail -1 <<< "$msg")"
  fi
}
fit=$R/rain-like/fit.h5 rs=$R/rain-like/s01/response-0deg.h5
REPORT=("$B/report" --params "$P/report.yaml" --in "$R/rain-like/s01/packing.h5" "$R/rain-like/profile-0deg.h5"
        "$R/rain-like/profile-45deg.h5" "$fit" --params-dir "$P")
refused "report --html naming an input" "$fit" -- "${REPORT[@]}" --html "$fit" --out "$dir/report.md"
refused "report --out naming a file of --params-dir" "$P/coarse-grain.yaml" -- "${REPORT[@]}" --out "$P/coarse-grain.yaml"
refused "report --html naming the --params file" "$P/report.yaml" -- "${REPORT[@]}" --html "$P/report.yaml" --out "$dir/r.md"
refused "response-summary --figure7 naming its input" "$rs" -- "$B/response-summary" --in "$rs" --figure7 "$rs"
refused "elastic-fit --out equal to --params" "$P/elastic-fit.yaml" -- "$B/elastic-fit" --params "$P/elastic-fit.yaml" \
  --in "$R/rain-like/profile-0deg.h5" "$R/rain-like/profile-45deg.h5" --out "$P/elastic-fit.yaml"
cp "$rs" "$dir/x.h5.tmp"
refused "coarse-grain --out X where X.tmp is an input" "$dir/x.h5.tmp" -- "$B/coarse-grain" --params "$P/coarse-grain.yaml" \
  --in "$dir/x.h5.tmp" "$R/rain-like/s02/response-0deg.h5" --out "$dir/x.h5"
ln -s "$rs" "$dir/link.h5"
refused "coarse-grain --out a symlink to an input" "$rs" -- "$B/coarse-grain" --params "$P/coarse-grain.yaml" \
  --in "$rs" "$R/rain-like/s02/response-0deg.h5" --out "$dir/link.h5"
mkfifo "$dir/fifo"
refused "coarse-grain --out a FIFO" "$dir/fifo" -- "$B/coarse-grain" --params "$P/coarse-grain.yaml" \
  --in "$rs" "$R/rain-like/s02/response-0deg.h5" --out "$dir/fifo"
[ -p "$dir/fifo" ] || { echo "FAIL: the FIFO was replaced"; failed=1; }
refused "response-summary --figure7 a FIFO" "$dir/fifo" -- "$B/response-summary" --in "$rs" --figure7 "$dir/fifo"
touch "$dir/plain"
refused "profile-table --out (a folder) naming a file" "$dir/plain" -- "$B/profile-table" --in "$R/rain-like/profile-0deg.h5" --out "$dir/plain"
echo "$cases cases"
exit $failed
