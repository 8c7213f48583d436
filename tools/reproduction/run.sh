#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-2-Clause
# Reproduces the report's figures: builds what is missing, then runs every
# tools/reproduction/fig*.py as `python figN.py BUILD_DIR OUT_DIR`, and departures.py, which
# measures the numbers docs/reproduction.md gives for where the model departs from the report.
# Usage: tools/reproduction/run.sh [BUILD_DIR [OUT_DIR]]   (defaults: build, BUILD_DIR/reproduction)
# DRUMFMU_REPRO_NO_BUILD=1 uses BUILD_DIR as it is (the test does, while ctest runs in it).
# Exit status: 0 when every script ran and wrote its PNG, else 1 after naming the scripts that failed.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${1:-$top/build}
out=${2:-$build/reproduction}
py=${DRUMFMU_PYTHON:-$top/.venv/bin/python}
if [ ! -x "$py" ]; then
  "$top/tools/setup.sh" || exit 1
fi
if [ "${DRUMFMU_REPRO_NO_BUILD:-0}" != 1 ]; then
  if [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null || exit 1
  fi
  # everything, as the other figures may need any tool the tree builds
  cmake --build "$build" -j2 >/dev/null || exit 1
fi
mkdir -p "$out"
failed=()
for script in "$here"/fig*.py "$here/departures.py"; do
  name=$(basename "$script" .py)
  stamp="$out/.$name.started"
  : >"$stamp"
  echo "== $name" >&2
  if ! "$py" "$script" "$build" "$out" >"$out/$name.log" 2>&1; then
    echo "run.sh: $name failed; its output is in $out/$name.log:" >&2
    tail -5 "$out/$name.log" >&2
    failed+=("$name")
    continue
  fi
  # a script that exits 0 must have written a PNG during this run
  if [ -z "$(find "$out" -maxdepth 1 -name '*.png' -newer "$stamp" -print -quit)" ]; then
    echo "run.sh: $name exited 0 but wrote no PNG in $out" >&2
    failed+=("$name")
  fi
  rm -f "$stamp"
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "run.sh: failed: ${failed[*]}" >&2
  exit 1
fi
ls "$out"/*.png
