# SPDX-License-Identifier: BSD-2-Clause
# Each folder below holds one suite; ctest runs them all.

# A decimal-comma locale for the locale tests of tests/fmu and tests/drumsim, made here
# because few machines install one; the tests find it through LOCPATH or an argument.
set(DRUMFMU_TEST_LOCALES ${CMAKE_CURRENT_BINARY_DIR}/locale)
find_program(DRUMFMU_LOCALEDEF localedef)
if(DRUMFMU_LOCALEDEF)
  add_custom_command(
    OUTPUT ${DRUMFMU_TEST_LOCALES}/stamp
    COMMAND ${CMAKE_COMMAND} -E make_directory ${DRUMFMU_TEST_LOCALES}
    COMMAND sh -c "'${DRUMFMU_LOCALEDEF}' -i de_DE -f UTF-8 '${DRUMFMU_TEST_LOCALES}/de_DE.UTF-8' >/dev/null 2>&1 || true"
    COMMAND ${CMAKE_COMMAND} -E touch ${DRUMFMU_TEST_LOCALES}/stamp
    COMMENT "Generating the de_DE.UTF-8 locale for the locale tests"
    VERBATIM)
  add_custom_target(test_locale_de ALL DEPENDS ${DRUMFMU_TEST_LOCALES}/stamp)
endif()
# Every test is registered on every machine, so that ctest counts the whole suite: one whose
# tool is missing here (the venv, python3, clang, valgrind, script) is registered by
# drumfmu_skipped_test instead, which prints why and exits 77, reported as skipped.
# tests/run_all.sh fails under CI (CI=true) when any test was skipped.
function(drumfmu_skipped_test name reason)
  add_test(NAME ${name} COMMAND sh -c "echo 'skipped: ${reason}'; exit 77")
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
endfunction()

# The one test kit (testkit.h): the assertions every test uses (testkit), and the FMU loader
# with its helpers over the FMI API (fmu_testkit), which reads variables by name through the
# table generated from modelDescription.xml.
add_library(testkit STATIC testkit.c)
target_include_directories(testkit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
add_library(fmu_testkit STATIC testkit_fmu.c ${DRUMFMU_VR_TABLE})
add_dependencies(fmu_testkit fmu_vr_table)
target_include_directories(fmu_testkit PUBLIC ${PROJECT_SOURCE_DIR}/fmu)
target_link_libraries(fmu_testkit PUBLIC testkit drum_model ${CMAKE_DL_LIBS} m)

# The C sources keep the layout of .clang-format.
add_test(NAME layers_format COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layers_format PROPERTIES SKIP_RETURN_CODE 77)

foreach(_suite model fmu drumsim physics stability peers bench reproduction examples system sweep)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_suite}/CMakeLists.txt)
    add_subdirectory(${_suite})
  endif()
endforeach()
