#!/bin/sh
# SPDX-License-Identifier: BSD-2-Clause
# run_scenes.sh DRUMSIM FMU SCENE_DIR OUT_DIR: every shipped scene resolves against the FMU (names,
# units, ranges, signals) and runs to its end (about 5 s of CPU for all), and each shows the
# row count its [run] section asks for and the regime it is written to show:
#   rows: stop_time / output_interval + 1, or, where the scene refines its grid while the pile
#     flows, between that and stop_time / refine + 1 (plus the grid's own points);
#   regime, from the flowing and avalanches columns (releases, stops = flowing 1 -> 0, flowing at
#     the end):
#     avalanching  at least 2 releases, each stopped;
#     continuous   one release, no stop, flowing at the end;
#     both         at least one stop, and flowing at the end (avalanches, then continuous flow);
#     reversing    avalanching, and theta on both sides of 0 past theta_0 = 30 deg (Omega < 0).
drumsim=$1 fmu=$2 dir=$3 out=$4
mkdir -p "$out"
expect() {
  case "$1" in
    default | fig2_omega_* | startup_ramp) echo avalanching ;;
    hysteresis | sine_continuous) echo continuous ;;
    transition_steps) echo both ;;
    stop_reverse) echo reversing ;;
    *) echo unknown ;;
  esac
}
# the value of KEY in the scene's [run] section (comments stripped)
run_value() {
  awk -v k="$2" '/^\[/ { in_run = ($0 == "[run]") } in_run { sub(/#.*/, ""); n = split($0, p, "="); if (n == 2) { gsub(/[ \t]/, "", p[1]); gsub(/[ \t]/, "", p[2]); if (p[1] == k) print p[2] } }' "$1"
}
n=0 bad=0
for s in "$dir"/*.scene; do
  name=$(basename "$s" .scene)
  if ! "$drumsim" run "$fmu" --scene "$s" --output-file "$out/$name.csv"; then
    echo "FAIL: scene $s"; exit 1
  fi
  want=$(expect "$name")
  stop=$(run_value "$s" stop_time) every=$(run_value "$s" output_interval) refine=$(run_value "$s" refine)
  summary=$(awk -F, -v stop="$stop" -v every="$every" -v refine="$refine" -v want="$want" '
    NR == 1 { for (i = 1; i <= NF; i++) { gsub(/"/, "", $i); col[$i] = i } next }
    { f = $col["flowing"]; a = $col["avalanches"]; th = $col["theta"]
      if (NR > 2 && pf == 1 && f == 0) stops++
      pf = f; rows++; tmin = (NR == 2 || th < tmin) ? th : tmin; tmax = (NR == 2 || th > tmax) ? th : tmax }
    END {
      lo = int(stop / every + 0.5) + 1; hi = refine == "" ? lo : lo + int(stop / refine + 0.5) + 1
      rows_ok = rows >= lo && rows <= hi
      aval = a >= 2 && stops == a
      if (want == "avalanching") ok = aval
      else if (want == "continuous") ok = a == 1 && stops == 0 && f == 1
      else if (want == "both") ok = stops >= 1 && f == 1
      else if (want == "reversing") ok = aval && tmin < -0.5236 && tmax > 0.5236
      else ok = 0
      printf "%d rows (expected %s), %d releases, %d stops, flowing at the end %d, theta in [%.4f, %.4f] rad: %s %s\n",
             rows, lo == hi ? lo : lo " to " hi, a, stops, f, tmin, tmax, want, (rows_ok && ok) ? "ok" : "FAIL"
    }' "$out/$name.csv")
  echo "$name: $summary"
  case "$summary" in *FAIL) bad=$((bad + 1)) ;; esac
  n=$((n + 1))
done
[ "$n" -ge 10 ] || { echo "FAIL: expected at least 10 scenes in $dir, found $n"; exit 1; }
[ "$bad" -eq 0 ] || { echo "FAIL: $bad scene(s) without their row count or regime"; exit 1; }
echo "all $n scenes ran with their row counts and regimes"
