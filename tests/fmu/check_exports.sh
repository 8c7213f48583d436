#!/bin/sh
# SPDX-License-Identifier: BSD-2-Clause
# The FMU's dynamic symbol table holds the fmi2 functions and nothing else: exactly the 44 of
# include/fmi2_functions.h, whose list the C preprocessor expands here.
# Usage: check_exports.sh RotatingDrum.so path/to/fmi2_functions.h [cc]
set -eu
so=$1
header=$2
cc=${3:-cc}
want=$(printf '#include "%s"\n#define X(name) fmi2##name\nFMI2_ALL_FUNCTIONS(X)\n' "$header" |
  "$cc" -E -P -x c - | tr -s ' \t' '\n\n' | grep '^fmi2' | sort)
nwant=$(printf '%s\n' "$want" | grep -c . || true)
if [ "$nwant" -ne 44 ]; then
  echo "$header lists $nwant fmi2 functions, FMI 2.0 has 44:"; printf '%s\n' "$want"; exit 1
fi
syms=$(nm -D --defined-only "$so" | awk '{print $NF}' | sort)
extra=$(printf '%s\n' "$syms" | grep -v '^fmi2' || true)
if [ -n "$extra" ]; then
  echo "exported besides fmi2*:"; printf '%s\n' "$extra"; exit 1
fi
got=$(printf '%s\n' "$syms" | grep '^fmi2' || true)
if [ "$got" != "$want" ]; then
  echo "the exported fmi2 functions differ from $header (< missing, > extra):"
  printf '%s\n' "$want" > "${TMPDIR:-/tmp}/check_exports.want.$$"
  printf '%s\n' "$got" | diff "${TMPDIR:-/tmp}/check_exports.want.$$" - || true
  rm -f "${TMPDIR:-/tmp}/check_exports.want.$$"
  exit 1
fi
echo "check_exports: the $nwant fmi2 functions of $(basename "$header") and nothing else"
