#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-2-Clause
# The coupled example in one command: builds what is missing, runs DrumMotor.ssp through
# drumsim system on drum_motor.scene (120 s at 0.01 s) and plots it.
# Usage: tools/examples/DrumMotor/run_example.sh [OUT_PREFIX]   (default build/drum_motor)
# DRUMMOTOR_BUILD names another build tree (default build/).
set -euo pipefail
top=$(cd "$(dirname "$0")/../../.." && pwd)
build=${DRUMMOTOR_BUILD:-$top/build}
out=${1:-$build/drum_motor}
if [ ! -x "$build/tools/drumsim/drumsim" ] || [ ! -f "$build/DrumMotor.ssp" ]; then
  "$top/tools/setup.sh"
  cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" -j2 >/dev/null
fi
"$build/tools/drumsim/drumsim" system "$build/DrumMotor.ssp" --scene "$top/tools/examples/DrumMotor/drum_motor.scene" \
  --output-file "$out.csv"
"$top/.venv/bin/python" "$top/tools/examples/DrumMotor/plot_drum_motor.py" "$out.csv" "$out.png"
