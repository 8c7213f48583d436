#!/bin/sh
# SPDX-License-Identifier: BSD-2-Clause
# progress_bar.sh SCRIPT DRUMSIM SSP DIR: drumsim system draws its bar when stderr is a terminal
# (script(1) provides one) and the run lasts over a second, and writes nothing to stderr when it
# is a file. The run under script is lengthened until the bar shows; 8 s without it fails.
script=$1 drumsim=$2 ssp=$3 dir=$4
mkdir -p "$dir"
stop=600
while :; do
  cmd="'$drumsim' system '$ssp' --stop-time $stop --step 0.01 --output-interval 10 --output-file /dev/null"
  start=$(date +%s.%N)
  "$script" -qec "$cmd" "$dir/typescript" >/dev/null 2>&1 || { echo "FAIL: the run under script failed"; exit 1; }
  took=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
  grep -q '%  t = ' "$dir/typescript" && { echo "bar drawn on the terminal during a $took s run"; break; }
  if awk -v t="$took" 'BEGIN { exit !(t >= 8) }'; then
    echo "FAIL: no progress bar on a terminal after a $took s run"; tail -c 2000 "$dir/typescript" | cat -v; exit 1
  fi
  stop=$((stop * 2))
done
sh -c "'$drumsim' system '$ssp' --stop-time 10 --output-file '$dir/out.csv'" 2>"$dir/stderr.txt" ||
  { echo "FAIL: the run failed"; exit 1; }
[ ! -s "$dir/stderr.txt" ] || { echo "FAIL: stderr is not a terminal, yet drumsim wrote:"; cat "$dir/stderr.txt"; exit 1; }
echo "nothing written to stderr when it is a file"
