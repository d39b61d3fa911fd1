#!/usr/bin/env bash
# A RUN= prefix for the pipeline's stage commands (tests/cli/writes_only_out.sh): runs the
# stage under strace and fails (exit 3) if it created, opened for writing, renamed, linked
# or removed any path other than its outputs: the value of --out (a file, its .tmp, or
# anything inside it when it is a folder) and of --figure7 and --html, and the folders on the way to
# them. Only calls that succeeded count. Each traced command is listed in
# TRACE_DIR/commands.
# usage: trace_writes.sh TRACE_DIR COMMAND ARGS...
set -u
traces=$1
shift
mkdir -p "$traces"
log=$(mktemp "$traces/$(basename "$1").XXXXXX")
strace -f -qq -z -o "$log" \
  -e trace=open,openat,creat,mkdir,mkdirat,rename,renameat,renameat2,unlink,unlinkat,rmdir,truncate,link,linkat,symlink,symlinkat \
  "$@"
code=$?
outs=()
prev=
for a in "$@"; do
  case $prev in --out | --figure7 | --html) outs+=("$(realpath -m -- "$a")") ;; esac
  prev=$a
done
allowed() {  # PATH CALL
  local p=$1 call=$2 o
  case $p in /dev/null | /dev/tty) return 0 ;; esac
  for o in "${outs[@]}"; do
    [ "$p" = "$o" ] || [ "$p" = "$o.tmp" ] || [[ $p == "$o"/* ]] && return 0
    [[ $call == mkdir* && $o == "$p"/* ]] && return 0  # a missing folder on the way to an output
  done
  return 1
}
bad=0
writes=0
# Each path argument of a writing call (openat: only with a write or create flag).
while IFS= read -r line; do
  call=${line#* }
  call=${call%%(*}
  case $call in
    open | openat) [[ $line =~ O_WRONLY|O_RDWR|O_CREAT|O_TRUNC ]] || continue ;;
  esac
  rest=$line
  while [[ $rest =~ \"([^\"]*)\"(.*) ]]; do
    path=$(realpath -m -- "${BASH_REMATCH[1]}")
    rest=${BASH_REMATCH[2]}
    writes=$((writes + 1))
    allowed "$path" "$call" || { echo "trace_writes: $(basename "$1") wrote outside its outputs: $call $path" >&2; bad=1; }
  done
done < <(grep -E '^[0-9]+ (open|openat|creat|mkdir|mkdirat|rename|renameat|renameat2|unlink|unlinkat|rmdir|truncate|link|linkat|symlink|symlinkat)\(' "$log")
echo "$(basename "$1"): $writes paths written, outputs: ${outs[*]:-none}" >> "$traces/commands"
rm -f "$log"
[ "$bad" = 0 ] || exit 3
exit "$code"
