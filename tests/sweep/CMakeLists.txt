# SPDX-License-Identifier: BSD-2-Clause
# tools/sweep/sweep.py and tools/reproduction/fig10.py on RotatingDrum.fmu, through drumsim,
# fmpy and Dask (DRUMFMU_PYTHON: tests/fmu). A missing Python peer skips the test (exit 77).
if(DRUMFMU_PYTHON AND EXISTS ${DRUMFMU_PYTHON})
  foreach(_case identical failed bad_input fig10)
    add_test(NAME sweep_${_case}
             COMMAND ${DRUMFMU_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep.py ${_case}
                     ${DRUMFMU_FMU} $<TARGET_FILE:drumsim>)
    set_tests_properties(sweep_${_case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
  endforeach()
else()
  foreach(_case identical failed bad_input fig10)
    drumfmu_skipped_test(sweep_${_case} "no venv at ${DRUMFMU_PYTHON} (run tools/setup.sh)")
  endforeach()
endif()
