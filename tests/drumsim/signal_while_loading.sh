#!/bin/sh
# SPDX-License-Identifier: BSD-2-Clause
# signal_while_loading.sh DRUMSIM FMU WORK: SIGTERM while drumsim is not yet simulating must end it
# (killed by the signal, status 143) and leave no temporary folder. drumsim is held at a known
# point without timing anything: the FMU is unpacked, and the input file is a FIFO nobody writes.
drumsim=$1 fmu=$2 work=$3
rm -rf "$work" && mkdir -p "$work/tmp" || exit 1
mkfifo "$work/in.csv" || exit 1
TMPDIR="$work/tmp" "$drumsim" run "$fmu" --input-file "$work/in.csv" --output-file /dev/null &
pid=$!
# Waits (at most 20 s, far more than needed) until the FMU is unpacked and drumsim opens the FIFO.
i=0
while [ -z "$(ls -A "$work/tmp")" ] && [ $i -lt 400 ]; do sleep 0.05; i=$((i + 1)); done
[ -n "$(ls -A "$work/tmp")" ] || { echo "FAIL: drumsim never unpacked the FMU"; kill $pid; exit 1; }
sleep 0.2 # lets it get from unpacking to the FIFO; the result does not depend on it
kill -TERM $pid
wait $pid
rc=$?
left=$(ls -A "$work/tmp")
echo "exit $rc, left in TMPDIR: [$left]"
[ $rc -eq 143 ] || { echo "FAIL: expected death by SIGTERM (143)"; exit 1; }
[ -z "$left" ] || { echo "FAIL: the temporary folder was left behind"; exit 1; }
