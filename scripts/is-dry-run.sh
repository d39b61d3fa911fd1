#!/usr/bin/env bash
# Exits 0 when the make that runs this recipe was started with -n (--just-print,
# --dry-run): GNU make gathers its one-letter flags in the first word of MAKEFLAGS
# ("n", "kn", ...), the test Makefile.pipeline makes with $(firstword -$(MAKEFLAGS)).
# Recipes marked "+" run under make -n, so the scripts they call ask this first.
# usage: scripts/is-dry-run.sh && { echo "would ..."; exit 0; }
flags=${MAKEFLAGS-}
first=-${flags%% *}
case $first in
  *n*) exit 0;;
  *) exit 1;;
esac
