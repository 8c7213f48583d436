# SPDX-License-Identifier: BSD-2-Clause
# The report's figures (tools/reproduction/run.sh): every figure script writes its PNG, and the
# numbers docs/reproduction.md quotes still hold.
set(DRUMFMU_PYTHON ${PROJECT_SOURCE_DIR}/.venv/bin/python CACHE FILEPATH "Python with fmpy, for the fmpy test")
if(EXISTS ${DRUMFMU_PYTHON})
  add_test(NAME reproduction_figures
           COMMAND ${DRUMFMU_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_reproduction.py ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/out)
  set_tests_properties(reproduction_figures PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
else()
  drumfmu_skipped_test(reproduction_figures "no venv at ${DRUMFMU_PYTHON} (run tools/setup.sh)")
endif()
