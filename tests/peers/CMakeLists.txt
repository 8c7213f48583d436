# SPDX-License-Identifier: BSD-2-Clause
# Real FMI peers running RotatingDrum.fmu (fmpy is exercised in tests/fmu and tests/physics):
# libcosim through libcosimpy; INTO-CPS Maestro 2 and VDMCheck2, Java tools that
# `tools/setup.sh --peers` takes from Maven Central into .peers/ (tools/peers.sha256 pins them).
# OMSimulator is not among them: its PyPI package downloads its binaries at install time
# from a host this machine cannot reach.
if(EXISTS ${DRUMFMU_PYTHON})
  add_test(NAME peers_libcosim COMMAND ${DRUMFMU_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_libcosim.py ${DRUMFMU_FMU})
  add_test(NAME peers_maestro COMMAND ${DRUMFMU_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_maestro.py ${DRUMFMU_FMU}
           ${PROJECT_SOURCE_DIR}/.peers/maestro.jar)
  add_test(NAME peers_vdmcheck COMMAND ${DRUMFMU_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_vdmcheck.py ${DRUMFMU_FMU}
           ${PROJECT_SOURCE_DIR}/.peers/vdmcheck2)
  set_tests_properties(peers_libcosim peers_maestro peers_vdmcheck PROPERTIES TIMEOUT 600)
else()
  foreach(_t peers_libcosim peers_maestro peers_vdmcheck)
    drumfmu_skipped_test(${_t} "no venv at ${DRUMFMU_PYTHON} (run tools/setup.sh --peers)")
  endforeach()
endif()
