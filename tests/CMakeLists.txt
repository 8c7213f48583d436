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
foreach(_suite model fmu drumsim physics stability peers bench sweep)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_suite}/CMakeLists.txt)
    add_subdirectory(${_suite})
  endif()
endforeach()
