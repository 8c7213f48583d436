# SPDX-License-Identifier: BSD-2-Clause
# Stiff and extreme cases (docs/stability.md), through the FMI API of the built .fmu. One driver, one
# ctest per case; the loader and the unpacked .fmu are tests/fmu's (fmu_testkit, fmu_unpacked).
# All cases with their CPU times: test_stability <so> --all (docs/stability.md).
set(_so ${CMAKE_BINARY_DIR}/tests/fmu/unpacked/binaries/${DRUMFMU_PLATFORM}/RotatingDrum.so)

add_executable(test_stability test_stability.c)
target_link_libraries(test_stability PRIVATE fmu_testkit)
add_dependencies(test_stability fmu_unpacked)
if(DRUMFMU_SANITIZE)
  target_compile_options(test_stability PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(test_stability PRIVATE -fsanitize=address,undefined)
endif()

# Must match the case table in test_stability.c (test_stability <so> --list).
set(_cases omega_zero omega_tiny omega_fast reversal omega_steps W_2mm W_eq_R W_gt_R d_0.3mm d_10mm
           theta_start_24.6 theta_start_60 N_8 N_4000 rtol_1e-2 rtol_1e-12 step_1e-6 step_100 step_random
           cvode_fail)
set(_slow N_4000 rtol_1e-12)
foreach(_c IN LISTS _cases)
  add_test(NAME stability_${_c} COMMAND test_stability ${_so} ${_c})
  # a case that runs past 60 s counts as a hang (docs/stability.md); slow ones get twice that
  if(_c IN_LIST _slow)
    set_tests_properties(stability_${_c} PROPERTIES LABELS "stability;slow" TIMEOUT 120)
  else()
    set_tests_properties(stability_${_c} PROPERTIES LABELS "stability" TIMEOUT 60)
  endif()
endforeach()
