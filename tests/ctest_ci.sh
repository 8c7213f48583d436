#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-2-Clause
# ctest_ci.sh CTEST_ARGS...: runs ctest with the arguments given and passes its exit status on.
# Under CI (CI=true, as .ci/run's environment sets it) a test that was skipped fails the run
# too: every test is registered on every machine (tests/CMakeLists.txt) and skips only when
# a tool it needs is missing, and CI installs every tool (tools/setup.sh --peers).
set -uo pipefail
log=$(mktemp)
trap 'rm -f "$log"' EXIT
ctest "$@" 2>&1 | tee "$log"
rc=${PIPESTATUS[0]}
[ "$rc" -eq 0 ] || exit "$rc"
if [ "${CI:-}" = true ]; then
  skipped=$(sed -n '/^The following tests did not run:/,/^$/p' "$log" | grep -E '\((Skipped|Disabled)\)')
  if [ -n "$skipped" ]; then
    echo "FAIL: under CI every test must run, and these did not:"
    echo "$skipped"
    exit 1
  fi
fi
exit 0
