# SPDX-License-Identifier: BSD-2-Clause
# Unit tests of src/ on their own (the acceptance tests go through the .fmu, elsewhere).
foreach(_t root5 mirror_ls torque torque_sign inertia start_steady state_load steep orders proj_cfl switch proj_rest qs counters static_stop)
  add_executable(test_${_t} test_${_t}.c)
  target_include_directories(test_${_t} PRIVATE ${PROJECT_SOURCE_DIR}/src ${SUNDIALS_INCLUDE_DIR})
  target_link_libraries(test_${_t} PRIVATE drum_model testkit m)
  if(DRUMFMU_SANITIZE)
    target_compile_options(test_${_t} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(test_${_t} PRIVATE -fsanitize=address,undefined)
  endif()
  add_test(NAME model_${_t} COMMAND test_${_t})
  set_tests_properties(model_${_t} PROPERTIES LABELS "model" TIMEOUT 60)
endforeach()

# The steady TSS model (src/drum_tss.c). test_tss_q takes its references in quad precision
# (libquadmath, which gcc ships); without it the test reports itself skipped.
find_library(DRUMFMU_QUADMATH NAMES quadmath libquadmath.so.0)
foreach(_t tss_q tss_angle tss_profile)
  add_executable(test_${_t} test_${_t}.c)
  target_include_directories(test_${_t} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(test_${_t} PRIVATE drum_model testkit m)
  if(DRUMFMU_SANITIZE)
    target_compile_options(test_${_t} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(test_${_t} PRIVATE -fsanitize=address,undefined)
  endif()
  add_test(NAME model_${_t} COMMAND test_${_t})
  # a few seconds of CPU each (quad-precision references, tanh-sinh over the profiles); the
  # limit is for a loaded machine
  set_tests_properties(model_${_t} PROPERTIES LABELS "model" TIMEOUT 150 SKIP_RETURN_CODE 77)
endforeach()
if(DRUMFMU_QUADMATH)
  target_link_libraries(test_tss_q PRIVATE ${DRUMFMU_QUADMATH})
else()
  target_compile_definitions(test_tss_q PRIVATE DRUMFMU_NO_QUADMATH)
endif()
