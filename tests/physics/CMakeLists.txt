# SPDX-License-Identifier: BSD-2-Clause
# Physics tests: the facts of docs/model.md section 5, checked through the FMI API of the built
# RotatingDrum.fmu (unpacked by tests/fmu's fmu_unpacked target, loaded with fmu_testkit).
set(_so ${CMAKE_BINARY_DIR}/tests/fmu/unpacked/binaries/${DRUMFMU_PLATFORM}/RotatingDrum.so)

add_library(phys_testkit STATIC phys.c)
target_link_libraries(phys_testkit PUBLIC fmu_testkit)
target_include_directories(phys_testkit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

set(_phys_tests rest invariants steady lowflux mean_flux mirror regularisation comm_step controller ramp quasi_steady release)
foreach(_t IN LISTS _phys_tests)
  add_executable(test_phys_${_t} test_phys_${_t}.c)
  target_link_libraries(test_phys_${_t} PRIVATE phys_testkit)
  add_dependencies(test_phys_${_t} fmu_unpacked)
  add_test(NAME physics_${_t} COMMAND test_phys_${_t} ${_so})
endforeach()
# Continuous flow at 0.3 rad/s on the quasi_steady level too (fact 3 holds there exactly)
add_test(NAME physics_steady_quasi_steady COMMAND test_phys_steady ${_so})
set_tests_properties(physics_steady_quasi_steady PROPERTIES ENVIRONMENT DRUMFMU_TEST_MODEL=2 TIMEOUT 120 LABELS physics)
# their reference is the steady TSS model of src/drum_tss.c
target_link_libraries(test_phys_lowflux PRIVATE drum_model)
target_link_libraries(test_phys_quasi_steady PRIVATE drum_model)

# The time-mean flux under CVODE, whose periodic window is exact to its tolerance.
add_test(NAME physics_mean_flux_cvode COMMAND test_phys_mean_flux ${_so} 3)
set_tests_properties(physics_mean_flux_cvode PROPERTIES TIMEOUT 120 LABELS physics)

# The communication-step independence under CVODE too (solver = cvode), whose fixed first step makes it bit-exact.
add_test(NAME physics_comm_step_cvode COMMAND test_phys_comm_step ${_so} 3)
set_tests_properties(physics_comm_step_cvode PROPERTIES TIMEOUT 120 LABELS physics)

# The avalanche against tools/bench/explicit's independent solution of the same model.
add_executable(test_phys_explicit test_phys_explicit.c)
target_link_libraries(test_phys_explicit PRIVATE phys_testkit)
add_dependencies(test_phys_explicit fmu_unpacked explicit_ref)
add_test(NAME physics_explicit COMMAND test_phys_explicit ${_so} $<TARGET_FILE:explicit_ref>)
set_tests_properties(physics_explicit PROPERTIES TIMEOUT 120 LABELS physics)

# fmpy against a C host replaying fmpy's co-simulation loop (DRUMFMU_PYTHON: tests/fmu).
add_executable(fmpy_scene fmpy_scene.c)
target_link_libraries(fmpy_scene PRIVATE phys_testkit)
target_compile_options(fmpy_scene PRIVATE -ffp-contract=off)
add_dependencies(fmpy_scene fmu_unpacked)
if(DRUMFMU_PYTHON AND EXISTS ${DRUMFMU_PYTHON})
  add_test(NAME physics_fmpy
           COMMAND ${DRUMFMU_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_phys_fmpy.py ${DRUMFMU_FMU}
                   $<TARGET_FILE:fmpy_scene> ${_so})
  set_tests_properties(physics_fmpy PROPERTIES TIMEOUT 300)
else()
  drumfmu_skipped_test(physics_fmpy "no venv at ${DRUMFMU_PYTHON} (run tools/setup.sh)")
endif()

# Each test keeps well under 20 s of CPU on one core; the limit is for a loaded machine.
set_tests_properties(physics_rest physics_invariants physics_steady physics_lowflux physics_mean_flux physics_mirror
                     physics_regularisation physics_comm_step physics_controller physics_ramp physics_quasi_steady
                     physics_release PROPERTIES TIMEOUT 120
                     LABELS physics)
