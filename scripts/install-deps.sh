#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs -- only those missing, so a machine
# that has them all does nothing. Needs root for apt-get; otherwise prints the exact
# command and exits 2. --tests: also what the test suite needs. Extra packages (e.g.
# lammps for the benchmark) may be passed as arguments.
set -euo pipefail
# What the build and a study need.
packages=(cmake g++ make pkg-config libeigen3-dev libsundials-dev libhdf5-dev hdf5-tools
          libyaml-cpp-dev libboost-program-options-dev doctest-dev libssl-dev libsleef-dev
          gnuplot-nox)
if [ "${1-}" = --tests ]; then
  shift
  # qemu-user: the tests run the static solve on other emulated CPUs (tests/response/emulate_machine.sh);
  # strace: a test traces every stage to show it writes nothing outside its outputs;
  # slurm-wlm, munge: a test runs the pipeline on a local SLURM cluster (scripts/local-slurm.sh);
  # python3, python3-h5py: tests run the Python examples of docs/export.md and the README.
  packages+=(qemu-user strace slurm-wlm munge python3 python3-h5py)
fi
packages+=("$@")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
install=(apt-get install -y --no-install-recommends "${missing[@]}")
if [ "$(id -u)" != 0 ]; then
  echo "install-deps: missing Debian packages: ${missing[*]}" >&2
  echo "install-deps: as root, run:  apt-get update && ${install[*]}" >&2
  exit 2
fi
echo "install-deps: installing ${missing[*]} (libsundials-dev alone pulls in ~700 MB the first time)"
apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${install[@]}" -qq
