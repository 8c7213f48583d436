# SPDX-License-Identifier: BSD-2-Clause
# Benchmarks: built with the project, run by hand (tools/bench/run_benchmarks.sh), never timed in tests.
# drum_bench: the production model (or a CVODE study variant) on the benchmark's driver loop;
# run_benchmarks.sh and accuracy/sweep.py run it.
add_executable(drum_bench drum_bench.c)
target_link_libraries(drum_bench PRIVATE drum_study)
add_subdirectory(explicit)
add_executable(narrow_decay narrow_decay.c)
target_link_libraries(narrow_decay PRIVATE drum_model)
# restart_cost prices a CVODE restart per face arrest (docs/benchmarks.md); it reads the
# model's internals, so it sees src/ and SUNDIALS' headers.
add_executable(restart_cost restart_cost.c)
target_include_directories(restart_cost PRIVATE ${PROJECT_SOURCE_DIR}/src ${SUNDIALS_INCLUDE_DIR})
target_link_libraries(restart_cost PRIVATE drum_model)
# phase_steps splits each avalanche's steps into its main and stop phases (docs/benchmarks.md,
# "The ceiling of this method"); it reads the model's internals too.
add_executable(phase_steps phase_steps.c)
target_include_directories(phase_steps PRIVATE ${PROJECT_SOURCE_DIR}/src ${SUNDIALS_INCLUDE_DIR})
target_link_libraries(phase_steps PRIVATE drum_model)
# step_cost times single communication steps (docs/benchmarks.md, "Step cost").
add_executable(step_cost step_cost.c)
target_link_libraries(step_cost PRIVATE drum_model)
