#!/bin/sh
# progress_bar.sh SCRIPT DRUMSIM FMU DIR: a run of more than a second draws a bar when stderr is a
# terminal (script(1) provides one) and writes nothing to stderr when it is a file.
script=$1 drumsim=$2 fmu=$3 dir=$4
mkdir -p "$dir"
cmd="'$drumsim' run '$fmu' --stop-time 60 --step 0.1 --output-file '$dir/out.csv'"
start=$(date +%s)
"$script" -qec "$cmd" "$dir/typescript" >/dev/null 2>&1 || { echo "FAIL: the run under script failed"; exit 1; }
took=$(($(date +%s) - start))
if [ "$took" -lt 2 ]; then
  echo "the run took under 2 s here: no bar expected, only checking the quiet case"
elif ! grep -q '%  t = ' "$dir/typescript"; then
  echo "FAIL: no progress bar on a terminal after a ${took} s run"; cat -v "$dir/typescript"; exit 1
else
  echo "bar drawn on the terminal during a ${took} s run"
fi
sh -c "$cmd" 2>"$dir/stderr.txt" || { echo "FAIL: the run failed"; exit 1; }
[ ! -s "$dir/stderr.txt" ] || { echo "FAIL: stderr is not a terminal, yet drumsim wrote:"; cat "$dir/stderr.txt"; exit 1; }
echo "nothing written to stderr when it is a file"
