# SPDX-License-Identifier: BSD-2-Clause
# DrumMotor.ssp: RotatingDrum and DCMotorPI as one SSP 1.0 system (make_ssp.py, the standard
# library only, so any Python 3 writes it).
find_program(DRUMFMU_PYTHON3 NAMES python3 python)
set(_py ${DRUMFMU_PYTHON3})
if(EXISTS ${DRUMFMU_PYTHON})
  set(_py ${DRUMFMU_PYTHON})
endif()
set(DRUMMOTOR_SSP ${PROJECT_BINARY_DIR}/DrumMotor.ssp CACHE INTERNAL "the coupled example's SSP archive")
if(_py)
  add_custom_command(
    OUTPUT ${DRUMMOTOR_SSP}
    COMMAND ${_py} ${CMAKE_CURRENT_SOURCE_DIR}/make_ssp.py --drum ${DRUMFMU_FMU} --motor ${DCMOTOR_FMU}
            -o ${DRUMMOTOR_SSP}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/make_ssp.py RotatingDrum_fmu DCMotorPI_fmu ${DRUMFMU_FMU} ${DCMOTOR_FMU}
    COMMENT "Writing DrumMotor.ssp"
    VERBATIM)
  add_custom_target(DrumMotor_ssp ALL DEPENDS ${DRUMMOTOR_SSP})
else()
  message(STATUS "DrumMotor.ssp not built: no Python 3 found")
endif()
