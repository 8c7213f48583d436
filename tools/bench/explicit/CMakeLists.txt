# SPDX-License-Identifier: BSD-2-Clause
# explicit_ref: the fixed-step explicit scheme with exact Coulomb projection (no CVODE), on the
# driver loop of drum_bench (tools/bench/drum_bench.c). Built with the project, run by
# tools/bench/accuracy/sweep.py; never timed in tests.
add_executable(explicit_ref explicit_ref.c)
target_link_libraries(explicit_ref PRIVATE drum_model)
