#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-2-Clause
# The numbers of docs/benchmarks.md, measured side by side in one run: this machine's speed
# varies two-fold within a day, so only ratios of runs made together are reported.
#   1. the default scene (600 s, 0.01 s steps, N = 200): solver auto (the default), cvode,
#      projection, and tools/bench/explicit/explicit_ref, REPEAT times in turn;
#   2. the same at N = 1600 (60 s): auto against cvode;
#   3. continuous flow (Omega = 0.3 rad/s, 60 s from rest, N = 200): auto against cvode;
#   4. the cost's slope in N (auto, 200 s, N = 50 to 1600);
#   5. the cost of single 1 ms steps (step_cost).
# Usage: tools/bench/run_benchmarks.sh [BUILD_DIR] [REPEAT]   (writes BUILD_DIR/bench/*.txt)
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
b=${1:-$top/build}
repeat=${2:-3}
bench="$b/tools/bench/drum_bench"
explicit="$b/tools/bench/explicit/explicit_ref"
out="$b/bench"; mkdir -p "$out"
key() { sed -n "s/.* $1=\([^ ]*\).*/\1/p"; }
cpu() { "$@" 2>/dev/null | key cpu; }

# median of the CPU times on stdin
median() { sort -g | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2}'; }

side_by_side() { # name T args... ; prints the median CPU of each contender
  local name=$1 T=$2; shift 2
  : > "$out/$name.raw"
  for r in $(seq "$repeat"); do
    for s in auto cvode projection explicit; do
      case $s in
        auto) line=$("$bench" T=$T h=0.01 solver=1 "$@" 2>/dev/null) ;;
        cvode) line=$("$bench" T=$T h=0.01 solver=3 "$@" 2>/dev/null) ;;
        projection) line=$("$bench" T=$T h=0.01 solver=2 "$@" 2>/dev/null) ;;
        explicit) line=$("$explicit" T=$T h=0.01 "$@" 2>/dev/null) ;;
      esac
      echo "$s $line" >> "$out/$name.raw"
    done
  done
  for s in auto cvode projection explicit; do
    m=$(grep "^$s " "$out/$name.raw" | key cpu | median)
    echo "$name $s cpu_median=$m rtf=$(python3 -c "print(round($T / $m, 1))")"
  done
}

{
  side_by_side default 600 N=200
  side_by_side fine 60 N=1600
  side_by_side continuous 60 N=200 Omega=0.3
} | tee "$out/side_by_side.txt"
python3 - "$out/side_by_side.txt" <<'PY' | tee "$out/ratios.txt"
import sys
rows = [l.split() for l in open(sys.argv[1])]
cpu = {(r[0], r[1]): float(r[2].split("=")[1]) for r in rows}
for scene in ("default", "fine", "continuous"):
    a = cpu[(scene, "auto")]
    print(f"{scene}: auto is {cpu[(scene, 'cvode')] / a:.2f} times faster than cvode, "
          f"{cpu[(scene, 'explicit')] / a:.2f} times faster than explicit_ref, "
          f"projection/auto CPU {cpu[(scene, 'projection')] / a:.2f}")
PY

for N in 50 100 200 400 800 1600; do
  echo "N=$N $("$bench" T=200 h=0.01 N=$N solver=1 2>/dev/null | key cpu)"
done | tee "$out/scaling.txt"
python3 - "$out/scaling.txt" <<'PY'
import math, sys
pts = [(int(a.split("=")[1]), float(b)) for a, b in (l.split() for l in open(sys.argv[1]))]
for (n1, c1), (n2, c2) in zip(pts, pts[1:]):
    print(f"slope N={n1}..{n2}: {math.log(c2 / c1) / math.log(n2 / n1):.2f}")
PY

"$b/tools/bench/step_cost" | tee "$out/step_cost.txt"
