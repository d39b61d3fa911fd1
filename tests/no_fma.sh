#!/usr/bin/env bash
# Runs a command under glibc's non-FMA libm code paths (GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA),
# which must give the same bits as the plain run. On a CPU where the mask changes no libm
# result (no FMA or AVX2 to mask), the masked run would repeat the plain one and prove
# nothing: then it is reported as skipped (exit 77, CTest's SKIP_RETURN_CODE), not passed.
# usage: no_fma.sh LIBM_PATH_PROBE COMMAND [ARGS...]
set -u
probe=$1
shift
mask=glibc.cpu.hwcaps=-AVX2,-FMA
plain=$("$probe") && masked=$(GLIBC_TUNABLES=$mask "$probe") || { echo "FAIL: the libm probe did not run"; exit 1; }
if [ "$plain" = "$masked" ]; then
  echo "SKIPPED: GLIBC_TUNABLES=$mask changes no libm result on this CPU (probe digest $plain both ways)"
  exit 77
fi
echo "libm path changed by the mask (probe $plain -> $masked); running under it: $*"
export GLIBC_TUNABLES=$mask
exec "$@"
