#!/usr/bin/env bash
# Every artifact a program reads is opened through lib/formats (formats::open, which checks
# the kind's whole schema): no code in lib/, stages/ or bench/ outside lib/artifact and
# lib/formats calls ArtifactReader::open itself, nor reads a dataset by a name, literal or
# composed (the typed readers of lib/formats do; root attributes are read by name where
# they are used; artifact-check walks every dataset a file lists, whatever its kind).
# usage: readers_in_one_module.sh SOURCE_DIR
set -u
cd "$1"
bypass=$(grep -rn 'ArtifactReader::open' lib stages bench --include='*.cpp' --include='*.hpp' |
         grep -v '^lib/artifact/\|^lib/formats/')
if [ -n "$bypass" ]; then
  echo "FAIL: artifacts opened without their schema (use gsr::formats::open):"
  echo "$bypass"
  exit 1
fi
reads() { grep -rnE '\.(doubles|int64s|uint64s|uint8s|has|info)\([^)]' lib stages bench --include='*.cpp' --include='*.hpp' |
          grep -v 'log\.info(\|^lib/formats/\|^lib/artifact/\|^stages/artifact-check\.cpp:'; }
named=$(reads | grep -c .)
if [ "$named" != 0 ]; then
  echo "FAIL: $named dataset reads by name outside lib/formats (give lib/formats a typed reader):"
  reads
  exit 1
fi
echo "ok: every artifact is opened and its datasets read by name in lib/formats only"
