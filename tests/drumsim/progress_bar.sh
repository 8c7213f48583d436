#!/bin/sh
# SPDX-License-Identifier: BSD-2-Clause
# progress_bar.sh SCRIPT DRUMSIM FMU DIR: a run of more than a second draws a bar when stderr is a
# terminal (script(1) provides one) and writes nothing to stderr when it is a file.
# The bar starts after one second of wall time, so the run under script (the default scene's
# avalanches, whose steps are the run's cost: output only every 10 s, which is cheap) is
# lengthened until the bar shows; a run of 8 s or more without it fails, whatever the
# machine's speed or load.
script=$1 drumsim=$2 fmu=$3 dir=$4
mkdir -p "$dir"
now() { date +%s.%N; }
stop=1000
while :; do
  cmd="'$drumsim' run '$fmu' --stop-time $stop --step 0.1 --output-interval 10 --output-file /dev/null"
  start=$(now)
  "$script" -qec "$cmd" "$dir/typescript" >/dev/null 2>&1 || { echo "FAIL: the run under script failed"; exit 1; }
  took=$(awk -v a="$start" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }')
  grep -q '%  t = ' "$dir/typescript" && break
  if awk -v t="$took" 'BEGIN { exit !(t >= 8) }'; then
    echo "FAIL: no progress bar on a terminal after a ${took} s run"; cat -v "$dir/typescript" | tail -c 2000; exit 1
  fi
  echo "no bar during a ${took} s run to t = $stop s: lengthening it"
  # aim at 3 s from the rate just measured, at least doubling
  stop=$(awk -v s="$stop" -v t="$took" 'BEGIN { n = (t > 0) ? s * 3 / t : 4 * s; if (n < 2 * s) n = 2 * s; printf "%d", n }')
done
echo "bar drawn on the terminal during a ${took} s run to t = $stop s"
# the same run with stderr a file: as long, so a bar would have been drawn
sh -c "$cmd" 2>"$dir/stderr.txt" || { echo "FAIL: the run failed"; exit 1; }
[ ! -s "$dir/stderr.txt" ] || { echo "FAIL: stderr is not a terminal, yet drumsim wrote:"; cat "$dir/stderr.txt"; exit 1; }
echo "nothing written to stderr when it is a file"
