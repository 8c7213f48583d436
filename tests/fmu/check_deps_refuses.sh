#!/bin/sh
# SPDX-License-Identifier: BSD-2-Clause
# check_deps.sh must fail, saying why, whenever it cannot see the library's dependencies: a
# check that passes on a file it never read proves nothing (it used to: a missing file gave
# an empty dependency list and exit 0). Usage: check_deps_refuses.sh check_deps.sh RotatingDrum.so
set -eu
check=$1
so=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

# expect_refusal NAME NEEDLE PATH_PREFIX ARG: exit status non-zero and NEEDLE in the message
expect_refusal() {
  name=$1 needle=$2 path=$3 arg=$4
  status=0
  out=$(PATH="$path$PATH" sh "$check" "$arg" 2>&1) || status=$?
  if [ "$status" -ne 0 ] && printf '%s\n' "$out" | grep -q -F -- "$needle"; then
    echo "check_deps_refuses: $name: exit $status, \"$out\""
  else
    echo "check_deps_refuses: $name: expected a failure saying \"$needle\", got exit $status: \"$out\"" >&2
    failures=$((failures + 1))
  fi
}

# a tool that fails, put first on PATH
fake() {
  mkdir -p "$tmp/$1"
  printf '#!/bin/sh\necho "%s: simulated failure" >&2\nexit 3\n' "$1" >"$tmp/$1/$1"
  chmod +x "$tmp/$1/$1"
}
fake objdump
fake ldd
printf 'not an ELF file\n' >"$tmp/text.so"

expect_refusal "missing file" "no such file" "" "/nonexistent/RotatingDrum.so"
expect_refusal "directory" "not a regular file" "" "$tmp"
expect_refusal "not a library" "objdump -p $tmp/text.so failed" "" "$tmp/text.so"
expect_refusal "objdump fails" "objdump: simulated failure" "$tmp/objdump:" "$so"
expect_refusal "ldd fails" "ldd: simulated failure" "$tmp/ldd:" "$so"
# and the real library still passes
if ! out=$(sh "$check" "$so" 2>&1); then
  echo "check_deps_refuses: the real library failed: $out" >&2
  failures=$((failures + 1))
fi
[ "$failures" -eq 0 ] || { echo "check_deps_refuses: $failures failure(s)" >&2; exit 1; }
echo "check_deps_refuses: all refusals as expected"
