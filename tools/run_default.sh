#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-2-Clause
# The main job: install what is missing, build RotatingDrum.fmu and drumsim, run the default
# scene through the FMU, plot it and print a summary. Usage: tools/run_default.sh [SCENE]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
scene=${1:-$top/tools/scenes/default.scene}
"$top/tools/setup.sh"
cmake -S "$top" -B "$top/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$top/build" -j2 >/dev/null
out="$top/build/default.csv"
"$top/build/tools/drumsim/drumsim" run "$top/build/RotatingDrum.fmu" --scene "$scene" --output-file "$out"
"$top/.venv/bin/python" "$top/tools/plot_drum.py" "$out" "$top/build/default.png"
"$top/.venv/bin/python" - "$out" <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
th = [math.degrees(float(r["theta"])) for r in rows]
print(f"{sys.argv[1]}: {len(rows)} samples to t = {float(rows[-1]['time']):g} s, "
      f"{int(float(rows[-1]['avalanches']))} avalanches, theta from {min(th):.2f} to {max(th):.2f} deg")
PY
echo "plot: $top/build/default.png"
