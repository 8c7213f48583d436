# SPDX-License-Identifier: BSD-2-Clause
# DCMotorPI.fmu: the drive for RotatingDrum in the coupled example, packaged like it.
set(_stage ${CMAKE_CURRENT_BINARY_DIR}/stage)
add_library(DCMotorPI SHARED motor.c fmi2_motor.c fmi2_motor_state.c fmi2_motor_unsupported.c)
target_include_directories(DCMotorPI PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(DCMotorPI PRIVATE m)
target_link_options(DCMotorPI PRIVATE
  -Wl,--version-script=${PROJECT_SOURCE_DIR}/fmu/exports.map
  -Wl,-z,defs
  -Wl,--as-needed)
set_target_properties(DCMotorPI PROPERTIES
  PREFIX ""
  OUTPUT_NAME DCMotorPI
  C_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${_stage}/binaries/${DRUMFMU_PLATFORM})

set(DCMOTOR_FMU ${PROJECT_BINARY_DIR}/DCMotorPI.fmu CACHE INTERNAL "the packaged motor FMU")
set(DCMOTOR_MODEL_DESCRIPTION ${CMAKE_CURRENT_SOURCE_DIR}/modelDescription.xml CACHE INTERNAL "")
if(DRUMFMU_ZIP)
  set(_pack ${DRUMFMU_ZIP} -q -X -r ${DCMOTOR_FMU} modelDescription.xml binaries documentation)
else()
  set(_pack ${CMAKE_COMMAND} -E tar cf ${DCMOTOR_FMU} --format=zip modelDescription.xml binaries documentation)
endif()
add_custom_command(
  OUTPUT ${DCMOTOR_FMU}
  COMMAND ${CMAKE_COMMAND} -E rm -f ${DCMOTOR_FMU}
  COMMAND ${CMAKE_COMMAND} -E copy ${DCMOTOR_MODEL_DESCRIPTION} ${_stage}/modelDescription.xml
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/readme.md ${_stage}/documentation/readme.md
  COMMAND ${_pack}
  WORKING_DIRECTORY ${_stage}
  DEPENDS DCMotorPI ${DCMOTOR_MODEL_DESCRIPTION} ${CMAKE_CURRENT_SOURCE_DIR}/readme.md
  COMMENT "Packaging DCMotorPI.fmu"
  VERBATIM)
add_custom_target(DCMotorPI_fmu ALL DEPENDS ${DCMOTOR_FMU})

# Under DRUMFMU_SANITIZE the motor is instrumented too: drumsim (instrumented) loads it in the
# fmu_motor_* tests, and ASan then watches the FMU's own memory.
if(DRUMFMU_SANITIZE)
  target_compile_options(DCMotorPI PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                           -fno-sanitize-recover=undefined)
  target_link_options(DCMotorPI PRIVATE -fsanitize=address,undefined)
endif()
