#!/bin/sh
# SPDX-License-Identifier: BSD-2-Clause
# sanitize_suite.sh CMAKE SOURCE BUILD CC BUILD_TYPE PYTHON "TARGETS" CTEST: configures BUILD with
# -DDRUMFMU_SANITIZE=ON, builds only what the drumsim tests need, and runs them (all but the fuzz
# runs, which carry their own sanitizers, and this test itself).
cmake=$1 src=$2 build=$3 cc=$4 type=$5 python=$6 targets=$7 ctest=$8
log=$build.log
# Two ctest runs at once (people share the build tree) must not build the same tree together.
if command -v flock >/dev/null 2>&1 && [ -z "$DRUMSIM_SANITIZE_LOCKED" ]; then
  mkdir -p "$(dirname "$build")"
  export DRUMSIM_SANITIZE_LOCKED=1
  exec flock "$build.lock" sh "$0" "$@"
fi
"$cmake" -S "$src" -B "$build" -DDRUMFMU_SANITIZE=ON -DCMAKE_C_COMPILER="$cc" -DCMAKE_BUILD_TYPE="$type" \
  -DDRUMFMU_PYTHON="$python" >"$log" 2>&1 || { cat "$log"; echo "FAIL: configure"; exit 1; }
for t in $targets; do
  "$cmake" --build "$build" --target "$t" -j2 >>"$log" 2>&1 || { tail -40 "$log"; echo "FAIL: build $t"; exit 1; }
done
"$ctest" --test-dir "$build" -R '^drumsim_' -E 'drumsim_fuzz|drumsim_sanitize' --output-on-failure -j2
