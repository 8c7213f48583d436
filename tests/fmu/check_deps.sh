#!/bin/sh
# SPDX-License-Identifier: BSD-2-Clause
# The FMU needs no shared library but libc and libm (SUNDIALS and the model are inside),
# so it runs on a machine without them. Usage: check_deps.sh RotatingDrum.so
# Each tool runs on its own and its status is checked before its output is filtered: sh has
# no pipefail, and a failing tool at the head of a pipeline used to leave an empty list,
# which read as "no unexpected library" (a missing file passed).
set -eu
fail() {
  echo "check_deps: $*" >&2
  exit 1
}
[ $# -eq 1 ] || fail "usage: check_deps.sh RotatingDrum.so"
so=$1
[ -e "$so" ] || fail "$so: no such file"
[ -f "$so" ] || fail "$so: not a regular file"
[ -r "$so" ] || fail "$so: not readable"
dyn=$(objdump -p "$so" 2>&1) || fail "objdump -p $so failed: $dyn"
libs=$(ldd "$so" 2>&1) || fail "ldd $so failed: $libs"
needed=$(printf '%s\n' "$dyn" | awk '/NEEDED/ {print $2}' | sort | tr '\n' ' ')
# the model calls libm and libc: no NEEDED entry at all means objdump's output was not read
[ -n "$needed" ] || fail "objdump -p $so lists no NEEDED library: not a dynamic library?"
deps=$(printf '%s\n' "$libs" | awk '{print $1}' | grep -v -E '^(linux-vdso\.so\.[0-9]+|/lib6?4?/ld-linux[-a-z0-9_.]*\.so\.[0-9]+|libc\.so\.6|libm\.so\.6)$' || true)
if [ -n "$deps" ]; then
  echo "unexpected shared libraries:"; printf '%s\n' "$libs"; exit 1
fi
echo "check_deps: DT_NEEDED = $needed"
