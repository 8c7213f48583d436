#!/bin/sh
# SPDX-License-Identifier: BSD-2-Clause
# run_fuzz.sh FUZZER SCRATCH CORPUS: a short bounded libFuzzer run. New inputs go to SCRATCH (emptied
# first) so that the committed CORPUS only seeds the run. Exit 77 (skipped) when FUZZER was not built
# because no compiler here supports -fsanitize=fuzzer. libFuzzer's own exit code for a bug it reports
# (a deadly signal, such as the harnesses' __builtin_trap, or a leak) is also 77 unless told otherwise,
# which ctest would count as a skip: -error_exitcode=1 makes those failures.
fuzzer=$1 scratch=$2 corpus=$3
if [ ! -x "$fuzzer" ]; then echo "no $fuzzer (no -fsanitize=fuzzer support): skipped"; exit 77; fi
rm -rf "$scratch" && mkdir -p "$scratch" || exit 1
cd "$scratch" || exit 1
exec "$fuzzer" -error_exitcode=1 -runs=20000 -max_total_time=10 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$scratch/" "$scratch" "$corpus"
