# SPDX-License-Identifier: BSD-2-Clause
# FMU tests. All but test_fmu_xml_model go through the FMI API of the built RotatingDrum.fmu:
# it is unzipped here and its .so loaded with dlopen, as a host would.
set(_unpacked ${CMAKE_CURRENT_BINARY_DIR}/unpacked)
set(_so ${_unpacked}/binaries/${DRUMFMU_PLATFORM}/RotatingDrum.so)
find_program(DRUMFMU_UNZIP unzip)
if(DRUMFMU_UNZIP)
  set(_extract ${DRUMFMU_UNZIP} -q -o ${DRUMFMU_FMU} -d ${_unpacked})
else()
  set(_extract ${CMAKE_COMMAND} -E chdir ${_unpacked} ${CMAKE_COMMAND} -E tar xf ${DRUMFMU_FMU})
endif()
add_custom_command(
  OUTPUT ${_unpacked}/stamp
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${_unpacked}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_unpacked}
  COMMAND ${_extract}
  COMMAND ${CMAKE_COMMAND} -E touch ${_unpacked}/stamp
  DEPENDS RotatingDrum_fmu ${DRUMFMU_FMU}
  COMMENT "Unpacking RotatingDrum.fmu for the FMU tests"
  VERBATIM)
add_custom_target(fmu_unpacked ALL DEPENDS ${_unpacked}/stamp)

set(_locales ${DRUMFMU_TEST_LOCALES}) # made in tests/CMakeLists.txt

# fmu_testkit (tests/testkit.h) loads the unpacked .so.
set(_fmu_tests sequence bad_input instances resources state reset logging locale dostep_cost xml_model dostep_args reentry forged_state degenerate rollback max_steps feedthrough start)
foreach(_t IN LISTS _fmu_tests)
  add_executable(test_fmu_${_t} test_fmu_${_t}.c)
  target_link_libraries(test_fmu_${_t} PRIVATE fmu_testkit)
  add_dependencies(test_fmu_${_t} fmu_unpacked)
  if(DRUMFMU_SANITIZE)
    target_compile_options(test_fmu_${_t} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(test_fmu_${_t} PRIVATE -fsanitize=address,undefined)
  endif()
endforeach()
foreach(_t sequence bad_input instances resources state reset logging dostep_args reentry forged_state degenerate rollback max_steps feedthrough start)
  add_test(NAME fmu_${_t} COMMAND test_fmu_${_t} ${_so})
endforeach()
add_test(NAME fmu_state_counters COMMAND test_fmu_state ${_so} --counters)
# The suites that do not depend on avalanches again on the quasi_steady level (model = 2; every
# instance test_init_mode makes gets it). The others run the default scene's avalanching
# Omega = 0.02 rad/s, outside that level's validity, where it warns by design.
foreach(_t bad_input resources reset dostep_args reentry forged_state)
  add_test(NAME fmu_${_t}_quasi_steady COMMAND test_fmu_${_t} ${_so})
  set_tests_properties(fmu_${_t}_quasi_steady PROPERTIES ENVIRONMENT DRUMFMU_TEST_MODEL=2)
endforeach()

# These two compare the FMU's values against the model's own table.
target_link_libraries(test_fmu_xml_model PRIVATE drum_model)
target_link_libraries(test_fmu_bad_input PRIVATE drum_model)
add_test(NAME fmu_xml_model COMMAND test_fmu_xml_model)

find_package(Threads REQUIRED)
target_link_libraries(test_fmu_instances PRIVATE Threads::Threads)

add_test(NAME fmu_locale COMMAND test_fmu_locale ${_so} ${_locales})
set_tests_properties(fmu_locale PROPERTIES SKIP_RETURN_CODE 77)

# test_fmu_dostep_cost is a benchmark (run by hand: it prints ns per fmi2DoStep at rest);
# speed is never asserted by a test.
# The FMU's own memory (not instrumented by the sanitizer build) under valgrind: save,
# restore, serialize, discard and reset all allocate and free.
find_program(DRUMFMU_VALGRIND valgrind)
if(DRUMFMU_VALGRIND AND NOT DRUMFMU_SANITIZE)
  add_test(NAME fmu_valgrind COMMAND ${DRUMFMU_VALGRIND} --quiet --error-exitcode=1 --leak-check=full
                                     --errors-for-leak-kinds=definite,indirect $<TARGET_FILE:test_fmu_state> ${_so})
  set_tests_properties(fmu_valgrind PROPERTIES LABELS slow TIMEOUT 600)
  # An instance freed from inside its own logger is freed once, when the outer call returns.
  add_test(NAME fmu_valgrind_reentry COMMAND ${DRUMFMU_VALGRIND} --quiet --error-exitcode=1 --leak-check=full
                                             --errors-for-leak-kinds=definite,indirect
                                             $<TARGET_FILE:test_fmu_reentry> ${_so})
  set_tests_properties(fmu_valgrind_reentry PROPERTIES LABELS slow TIMEOUT 600)
elseif(NOT DRUMFMU_SANITIZE)
  drumfmu_skipped_test(fmu_valgrind "no valgrind on this machine (tools/setup.sh installs it)")
  drumfmu_skipped_test(fmu_valgrind_reentry "no valgrind on this machine (tools/setup.sh installs it)")
endif()

add_test(NAME fmu_exports COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.sh ${_so}
                                  ${PROJECT_SOURCE_DIR}/include/fmi2_functions.h ${CMAKE_C_COMPILER})
add_test(NAME fmu_deps COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_deps.sh ${_so})
add_test(NAME fmu_deps_refuses COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_deps_refuses.sh
                                        ${CMAKE_CURRENT_SOURCE_DIR}/check_deps.sh ${_so})

set(DRUMFMU_PYTHON ${PROJECT_SOURCE_DIR}/.venv/bin/python CACHE FILEPATH "Python with fmpy, for the fmpy test")
if(EXISTS ${DRUMFMU_PYTHON})
  add_test(NAME fmu_fmpy COMMAND ${DRUMFMU_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_fmu_fmpy.py ${DRUMFMU_FMU})
  set_tests_properties(fmu_fmpy PROPERTIES TIMEOUT 600)
  add_test(NAME fmu_default_tolerance
           COMMAND ${DRUMFMU_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_default_tolerance.py ${DRUMFMU_FMU})
  set_tests_properties(fmu_default_tolerance PROPERTIES SKIP_RETURN_CODE 77)
else()
  drumfmu_skipped_test(fmu_fmpy "no venv at ${DRUMFMU_PYTHON} (run tools/setup.sh)")
  drumfmu_skipped_test(fmu_default_tolerance "no venv at ${DRUMFMU_PYTHON} (run tools/setup.sh)")
endif()
