#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-2-Clause
# Every test: install what is missing, build, run the whole ctest suite, then the host's
# suite again under AddressSanitizer and UndefinedBehaviorSanitizer. Usage: tests/run_all.sh
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
"$top/tools/setup.sh" --peers
# CI builds with warnings as errors (DRUMFMU_WERROR); a local run warns and goes on.
werror=OFF
if [ "${CI:-}" = true ]; then werror=ON; fi
cmake -S "$top" -B "$top/build" -DCMAKE_BUILD_TYPE=Release -DDRUMFMU_WERROR=$werror >/dev/null
cmake --build "$top/build" -j2
# tests/ctest_ci.sh: ctest, and under CI (CI=true) a skipped test fails the run
"$top/tests/ctest_ci.sh" --test-dir "$top/build" --output-on-failure -j2
if [ "${DRUMFMU_SKIP_SANITIZE:-0}" != 1 ]; then
  cmake -S "$top" -B "$top/build-sanitize" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDRUMFMU_SANITIZE=ON \
    -DDRUMFMU_WERROR=$werror >/dev/null
  cmake --build "$top/build-sanitize" -j2
  # drumsim's own suite already ran under the sanitizers (the drumsim_sanitize test); here
  # the unit tests of src/ and the C hosts of the FMU, physics and stability suites, which
  # LeakSanitizer watches for the FMU's allocations too (the Python peers cannot load an instrumented host).
  "$top/tests/ctest_ci.sh" --test-dir "$top/build-sanitize" --output-on-failure -j2 -R '^(model|fmu|physics|stability)_' \
    -E 'fmpy|deps|exports|valgrind' -LE slow
fi
