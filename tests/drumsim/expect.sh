#!/bin/sh
# SPDX-License-Identifier: BSD-2-Clause
# expect.sh MODE REGEX COMMAND...: runs COMMAND and checks how it ended.
#   ok        exit 0, and REGEX found in its standard output or standard error
#   fail      exit 1 or 2 (never a signal or a sanitizer report), and exactly one line on standard
#             error besides warnings, matching REGEX: the clear one-line error
#   findings  exit 1 and REGEX found in standard output (validate's list)
mode=$1; regex=$2; shift 2
out=$(mktemp) err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT
"$@" >"$out" 2>"$err"
rc=$?
show() { echo "--- exit $rc; stdout:"; head -40 "$out"; echo "--- stderr:"; head -40 "$err"; }
if grep -q -e "AddressSanitizer" -e "runtime error:" -e "LeakSanitizer" "$err"; then
  echo "FAIL: a sanitizer reported a problem"; show; exit 1
fi
case $mode in
ok)
  [ "$rc" -eq 0 ] || { echo "FAIL: expected exit 0"; show; exit 1; }
  cat "$out" "$err" | grep -E -q -e "$regex" || { echo "FAIL: no line matches /$regex/"; show; exit 1; } ;;
fail)
  [ "$rc" -eq 1 ] || [ "$rc" -eq 2 ] || { echo "FAIL: expected exit 1 or 2"; show; exit 1; }
  n=$(grep -v -e "^drumsim: warning:" -e "^drumsim: FMU '.*' \[" "$err" | wc -l)
  [ "$n" -eq 1 ] || { echo "FAIL: expected one error line on stderr, got $n"; show; exit 1; }
  grep -v -e "^drumsim: warning:" -e "^drumsim: FMU '.*' \[" "$err" | grep -E -q -e "$regex" ||
    { echo "FAIL: the error does not match /$regex/"; show; exit 1; } ;;
findings)
  [ "$rc" -eq 1 ] || { echo "FAIL: expected exit 1"; show; exit 1; }
  grep -E -q -e "$regex" "$out" || { echo "FAIL: no finding matches /$regex/"; show; exit 1; } ;;
*) echo "expect.sh: unknown mode $mode"; exit 2 ;;
esac
cat "$err" "$out" | head -5
exit 0
