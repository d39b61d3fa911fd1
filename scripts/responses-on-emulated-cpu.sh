#!/usr/bin/env bash
# Reruns the overloads of one sample of a finished run on another CPU emulated by qemu
# (qemu-x86_64 -cpu MODEL: its CPUID gives Eigen other cache sizes and glibc other code
# paths) and compares each response's content_sha256 with the workflow's golden list.
# Emulation is about 15 times slower than the machine itself.
# usage: scripts/responses-on-emulated-cpu.sh RUN_DIR PREPARATION SAMPLE CPU_MODEL [BUILD_DIR]
#   e.g. scripts/responses-on-emulated-cpu.sh runs/paper grain-by-grain s01 Skylake-Server
# Exit 0 if every response matches, 1 otherwise.
set -u
run=$1 prep=$2 sample=$3 cpu=$4 build=${5:-build}
command -v qemu-x86_64 > /dev/null || { echo "needs qemu-x86_64 (Debian package qemu-user)" >&2; exit 2; }
workflow=$(basename "$run")
golden=golden/$workflow/CONTENT_SHA256
[ -f "$golden" ] || { echo "no $golden" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=0
for params in "$run"/params/overload-*.yaml; do
  dir=$(basename "$params" .yaml); dir=${dir#overload-}
  out="$tmp/response-$dir.h5"
  qemu-x86_64 -cpu "$cpu" "$build/bin/overload" --log-level warn --params "$params" \
    --in "$run/$prep/$sample/packing.h5" --out "$out" 2> "$tmp/log" || { cat "$tmp/log"; failed=1; continue; }
  got=$("$build/bin/artifact-check" --in "$out" | awk '{print $NF}')
  want=$(awk -v f="./$prep/$sample/response-$dir.h5" '$2 == f {print $1}' "$golden")
  if [ "$got" = "$want" ]; then echo "ok: $prep/$sample/response-$dir.h5 on qemu -cpu $cpu: content $got"
  else echo "DIFFERS: $prep/$sample/response-$dir.h5 on qemu -cpu $cpu: content $got, golden ${want:-none}"; failed=1; fi
done
exit $failed
