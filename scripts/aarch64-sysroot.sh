#!/usr/bin/env bash
# Assembles the arm64 libraries the project links against into FOLDER, from Debian 12's
# own packages: Debian's arm64 -dev packages cannot be installed beside the amd64 ones, so
# each package (the -dev packages, and the libraries they depend on, first alternative
# of each dependency) is downloaded and unpacked there. Absolute symbolic links and the
# paths in SUNDIALS' CMake files are made to point inside FOLDER. As root (it adds the arm64
# architecture to apt and installs the cross compiler and qemu-user). Idempotent.
#   scripts/aarch64-sysroot.sh FOLDER
set -euo pipefail
root=$(mkdir -p "$1" && cd "$1" && pwd)
[ -f "$root/.complete" ] && exit 0
cd "$(dirname "$0")/.."
dpkg --print-foreign-architectures | grep -qx arm64 || { dpkg --add-architecture arm64; apt-get update -qq; }
scripts/install-deps.sh g++-aarch64-linux-gnu qemu-user

# The packages: the closure of the roots' Depends, arm64 versions, minus tools and compilers.
packages=$(python3 - libhdf5-dev libyaml-cpp-dev libsundials-dev libsuitesparse-dev libboost-program-options-dev \
                     libssl-dev libsleef-dev libstdc++6 libgcc-s1 libc6 <<'PY'
import re, subprocess, sys
tools = {'debconf', 'dpkg', 'perl', 'perl-base', 'adduser', 'cmake', 'gcc', 'g++', 'cpp', 'binutils',
         'libc-dev-bin', 'libc6-dev', 'linux-libc-dev', 'libgcc-12-dev', 'libstdc++-12-dev', 'gfortran',
         'mpi-default-bin', 'mpi-default-dev', 'libopenmpi-dev', 'openmpi-bin', 'hdf5-helpers',
         'libcurl4-openssl-dev'}
seen, stack = set(), list(sys.argv[1:])
while stack:
    p = stack.pop()
    if p in seen or p in tools:
        continue
    info = subprocess.run(['apt-cache', 'show', '--no-all-versions', p + ':arm64'],
                          capture_output=True, text=True).stdout
    if not info:
        continue
    seen.add(p)
    for field in re.findall(r'^(?:Pre-)?Depends: (.*)$', info, re.M):
        for dependency in field.split(','):
            stack.append(dependency.split('|')[0].split()[0].split(':')[0])
print('\n'.join(sorted(seen)))
PY
)
debs=$root/.debs
mkdir -p "$debs"
(cd "$debs" && echo "$packages" | sed 's/$/:arm64/' | xargs apt-get download -qq 2>&1 | grep -v '^W: Download is performed unsandboxed' || true)
for deb in "$debs"/*.deb; do dpkg -x "$deb" "$root"; done
find "$root" -type l -lname '/*' | while read -r link; do
  target=$(readlink "$link")
  case $target in "$root"*) ;; *) ln -sfn "$root$target" "$link" ;; esac
done
for f in "$root"/usr/lib/aarch64-linux-gnu/cmake/sundials/*.cmake; do
  sed -i -e "s#\"/usr/#\"$root/usr/#g" -e "s#;/usr/#;$root/usr/#g" "$f"
done
rm -rf "$debs"
touch "$root/.complete"
echo "aarch64-sysroot: $(echo "$packages" | wc -l) arm64 packages in $root"
