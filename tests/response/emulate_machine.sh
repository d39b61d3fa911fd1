#!/usr/bin/env bash
# The static solve gives the same bits on every emulated machine: Eigen's cache sizes of
# CPUs seen in use (the golden machine, an AVX-512 EPYC, small and large caches), glibc
# without its AVX2/FMA paths, 1 and 2 threads, and whole other CPUs run by qemu (their
# CPUID gives Eigen other cache sizes and glibc other code paths). Before that, it checks that the test can
# fail: with the emulated sizes left in force (--unpinned) the bits must differ somewhere,
# otherwise the network no longer reaches Eigen's blocked kernels and the test proves nothing
# (at least two of the four must differ).
# usage: emulate_machine.sh EMULATE_MACHINE_BINARY
set -u
bin=$1
configs=(
  "32768 524288 8388608"      # Zen 1 (the pinned sizes)
  "49152 1048576 33554432"    # Zen 4 EPYC, AVX-512
  "16384 262144 2097152"
  "8192 131072 1048576"
)
# One run's digest; any failure or empty output ends the test.
digest() {
  local d
  d=$("$@") && [ -n "$d" ] || { echo "FAIL: '$*' exited $? or printed nothing" >&2; return 1; }
  echo "$d"
}

unpinned=()
for c in "${configs[@]}"; do d=$(digest "$bin" 1 $c --unpinned) || exit 1; unpinned+=("$d"); done
if [ "$(printf '%s\n' "${unpinned[@]}" | sort -u | wc -l)" -lt 2 ]; then
  echo "FAIL: the emulated cache sizes change no bit even unpinned: the network is too small to test anything"
  exit 1
fi

declare -A seen
run() { local d; d=$(digest "$bin" "$@") || exit 1; seen[$d]+="[$*] "; echo "$d  $*"; }
run 1
for c in "${configs[@]}"; do
  run 1 $c
  run 2 $c
  GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA run 2 $c
done
# qemu's CPU models report other caches to Eigen (Skylake-Server: 32K/4M/16M, qemu64:
# 64K/512K/16M); qemu64 also lacks AVX2 and FMA, so glibc takes its SSE2 paths.
if command -v qemu-x86_64 > /dev/null; then
  qemu_run() { qemu-x86_64 -cpu "$1" "$bin" 2 2> /dev/null; }  # qemu warns of every feature TCG lacks
  for cpu in Skylake-Server qemu64; do
    d=$(digest qemu_run $cpu) || exit 1
    seen[$d]+="[qemu -cpu $cpu] "; echo "$d  qemu -cpu $cpu"
  done
else
  echo "note: qemu-x86_64 (Debian qemu-user) not installed: whole-CPU emulation not run"
fi
if [ "${#seen[@]}" -ne 1 ]; then
  echo "FAIL: ${#seen[@]} different results:"
  for d in "${!seen[@]}"; do echo "  $d from ${seen[$d]}"; done
  exit 1
fi
echo "ok: one result on every emulated machine (unpinned: ${#unpinned[@]} runs, $(printf '%s\n' "${unpinned[@]}" | sort -u | wc -l) distinct)"
