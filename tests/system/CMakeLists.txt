# SPDX-License-Identifier: BSD-2-Clause
# The coupled system DrumMotor.ssp (tools/examples/DrumMotor): the file against the SSP
# schema, drumsim's system master (drumsim_system*, which the drumsim_sanitize test runs again
# under ASan and UBSan), and the same system in other masters.
if(EXISTS ${DRUMFMU_PYTHON})
  add_test(NAME system_ssp_schema COMMAND ${DRUMFMU_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_ssp_schema.py ${DRUMMOTOR_SSP})
  set_tests_properties(system_ssp_schema PROPERTIES SKIP_RETURN_CODE 77)
else()
  drumfmu_skipped_test(system_ssp_schema "no venv at ${DRUMFMU_PYTHON} (run tools/setup.sh)")
endif()
if(EXISTS ${DRUMFMU_PYTHON})
  add_test(NAME drumsim_system COMMAND ${DRUMFMU_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_system.py $<TARGET_FILE:drumsim>
                                       ${DRUMMOTOR_SSP} ${CMAKE_CURRENT_BINARY_DIR}/drumsim)
  add_test(NAME drumsim_system_bad_input COMMAND ${DRUMFMU_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.py $<TARGET_FILE:drumsim>
                                         ${DRUMMOTOR_SSP} ${CMAKE_CURRENT_BINARY_DIR}/bad_input)
  set_tests_properties(drumsim_system drumsim_system_bad_input PROPERTIES TIMEOUT 600)
else()
  drumfmu_skipped_test(drumsim_system "no venv at ${DRUMFMU_PYTHON} (run tools/setup.sh)")
  drumfmu_skipped_test(drumsim_system_bad_input "no venv at ${DRUMFMU_PYTHON} (run tools/setup.sh)")
endif()

# The same system in other masters, each against drumsim system --algorithm jacobi (tolerance
# derived in peer_kit.py); a test whose peer is missing exits 77.
if(EXISTS ${DRUMFMU_PYTHON})
  set(_ex ${PROJECT_SOURCE_DIR}/tools/examples/DrumMotor)
  add_test(NAME system_fmpy COMMAND ${DRUMFMU_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_fmpy_ssp.py $<TARGET_FILE:drumsim>
                                    ${DRUMMOTOR_SSP} ${CMAKE_CURRENT_BINARY_DIR}/fmpy)
  add_test(NAME system_libcosim COMMAND ${DRUMFMU_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_libcosim_ssp.py
                                        $<TARGET_FILE:drumsim> ${_ex}/make_ssp.py ${DRUMFMU_FMU} ${DCMOTOR_FMU}
                                        ${CMAKE_CURRENT_BINARY_DIR}/libcosim)
  add_test(NAME system_maestro COMMAND ${DRUMFMU_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_maestro_ssp.py
                                       $<TARGET_FILE:drumsim> ${_ex}/make_ssp.py ${_ex}/ssp_to_maestro.py ${DRUMFMU_FMU}
                                       ${DCMOTOR_FMU} ${PROJECT_SOURCE_DIR}/.peers/maestro.jar
                                       ${CMAKE_CURRENT_BINARY_DIR}/maestro)
  add_test(NAME system_container COMMAND ${DRUMFMU_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_container.py
                                         $<TARGET_FILE:drumsim> ${DRUMMOTOR_SSP} ${DRUMFMU_FMU} ${DCMOTOR_FMU}
                                         ${CMAKE_CURRENT_BINARY_DIR}/container)
  set_tests_properties(system_fmpy system_libcosim system_maestro system_container PROPERTIES SKIP_RETURN_CODE 77
                       TIMEOUT 900)
else()
  foreach(_t system_fmpy system_libcosim system_maestro system_container)
    drumfmu_skipped_test(${_t} "no venv at ${DRUMFMU_PYTHON} (run tools/setup.sh)")
  endforeach()
endif()

# The README's one command: it runs the example and writes the plot.
if(EXISTS ${DRUMFMU_PYTHON})
  add_test(NAME system_example
           COMMAND sh -c "DRUMMOTOR_BUILD='${PROJECT_BINARY_DIR}' '${PROJECT_SOURCE_DIR}/tools/examples/DrumMotor/run_example.sh' '${CMAKE_CURRENT_BINARY_DIR}/example' && test -s '${CMAKE_CURRENT_BINARY_DIR}/example.png' && test $(wc -l < '${CMAKE_CURRENT_BINARY_DIR}/example.csv') -eq 12002")
  set_tests_properties(system_example PROPERTIES TIMEOUT 600)
else()
  drumfmu_skipped_test(system_example "no venv at ${DRUMFMU_PYTHON} (run tools/setup.sh)")
endif()

# The progress bar of drumsim system: on a terminal once a run lasts over a second, never into
# a file.
if(DRUMSIM_SCRIPT)
  add_test(NAME drumsim_system_progress_bar
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/progress_bar.sh ${DRUMSIM_SCRIPT} $<TARGET_FILE:drumsim>
                   ${DRUMMOTOR_SSP} ${CMAKE_CURRENT_BINARY_DIR}/progress)
  set_tests_properties(drumsim_system_progress_bar PROPERTIES TIMEOUT 300)
else()
  drumfmu_skipped_test(drumsim_system_progress_bar "no script(1) to give drumsim a terminal")
endif()
