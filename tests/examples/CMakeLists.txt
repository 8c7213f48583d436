# SPDX-License-Identifier: BSD-2-Clause
# The example FMUs beside RotatingDrum, held to its rules: fmpy's validator, the fmi2-only
# symbol table, libc and libm only, and an independent reference (tools/examples/*/reference.py).
# Named fmu_motor_* so that the sanitizer pass over fmu_ runs them against the instrumented build.
set(_motor_so ${PROJECT_BINARY_DIR}/tools/examples/DCMotorPI/stage/binaries/${DRUMFMU_PLATFORM}/DCMotorPI.so)
set(_motor_src ${PROJECT_SOURCE_DIR}/tools/examples/DCMotorPI)
add_test(NAME fmu_motor_exports COMMAND sh ${PROJECT_SOURCE_DIR}/tests/fmu/check_exports.sh ${_motor_so}
                                        ${PROJECT_SOURCE_DIR}/include/fmi2_functions.h ${CMAKE_C_COMPILER})
add_test(NAME fmu_motor_deps COMMAND sh ${PROJECT_SOURCE_DIR}/tests/fmu/check_deps.sh ${_motor_so})
# The reference is RK4 at 1e-5 s with the switches located; `reference.py --estimate` gives
# |ref(1e-5) - ref(2e-5)| = 3.6e-9 A, 2.6e-9 V, 2.6e-11 rad/s, about 15 times the error of
# ref(1e-5) (fourth order), and the FMU is exact to round-off: 1e-8 covers all three.
add_test(NAME fmu_motor_verify COMMAND drumsim verify ${DCMOTOR_FMU} --reference ${_motor_src}/DCMotorPI_ref.csv
                                       --rtol 0 --atol 1e-8)
if(EXISTS ${DRUMFMU_PYTHON})
  add_test(NAME fmu_motor_fmpy COMMAND ${DRUMFMU_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_motor_fmu.py ${DCMOTOR_FMU})
  # VDMCheck2's formal FMI 2.0 rules, with RotatingDrum's script (it takes the FMU's path).
  add_test(NAME peers_motor_vdmcheck COMMAND ${DRUMFMU_PYTHON} ${PROJECT_SOURCE_DIR}/tests/peers/test_vdmcheck.py
                                             ${DCMOTOR_FMU} ${PROJECT_SOURCE_DIR}/.peers/vdmcheck2)
  set_tests_properties(peers_motor_vdmcheck PROPERTIES TIMEOUT 600)
else()
  drumfmu_skipped_test(fmu_motor_fmpy "no venv at ${DRUMFMU_PYTHON} (run tools/setup.sh)")
  drumfmu_skipped_test(peers_motor_vdmcheck "no venv at ${DRUMFMU_PYTHON} (run tools/setup.sh)")
endif()

# Its FMI API from C: refusals that change nothing, forged states, instances in threads.
find_package(Threads REQUIRED)
add_executable(test_motor_api test_motor_api.c)
target_include_directories(test_motor_api PRIVATE ${_motor_src})
target_link_libraries(test_motor_api PRIVATE fmu_testkit Threads::Threads)
add_dependencies(test_motor_api DCMotorPI_fmu)
if(DRUMFMU_SANITIZE)
  target_compile_options(test_motor_api PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(test_motor_api PRIVATE -fsanitize=address,undefined)
endif()
add_test(NAME fmu_motor_api COMMAND test_motor_api ${_motor_so})

# drumsim's FMI 2.0 rules and fmpy's XSD: no error and no warning.
add_test(NAME fmu_motor_validate COMMAND drumsim validate ${DCMOTOR_FMU})
set_tests_properties(fmu_motor_validate PROPERTIES PASS_REGULAR_EXPRESSION ": 0 errors, 0 warnings")
