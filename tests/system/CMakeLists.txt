# The coupled system DrumMotor.ssp (tools/examples/DrumMotor): the file against the SSP
# schema, drumsim's system master, and the same system in other masters.
if(EXISTS ${DRUMFMU_PYTHON})
  add_test(NAME system_ssp_schema COMMAND ${DRUMFMU_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_ssp_schema.py ${DRUMMOTOR_SSP})
  set_tests_properties(system_ssp_schema PROPERTIES SKIP_RETURN_CODE 77)
endif()
if(EXISTS ${DRUMFMU_PYTHON})
  add_test(NAME system_drumsim COMMAND ${DRUMFMU_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_system.py $<TARGET_FILE:drumsim>
                                       ${DRUMMOTOR_SSP} ${CMAKE_CURRENT_BINARY_DIR}/drumsim)
  add_test(NAME system_bad_input COMMAND ${DRUMFMU_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.py $<TARGET_FILE:drumsim>
                                         ${DRUMMOTOR_SSP} ${CMAKE_CURRENT_BINARY_DIR}/bad_input)
  set_tests_properties(system_drumsim system_bad_input PROPERTIES TIMEOUT 600)
endif()
