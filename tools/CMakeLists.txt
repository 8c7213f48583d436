# SPDX-License-Identifier: BSD-2-Clause
# Host tools.
add_subdirectory(examples) # the companion FMUs and DrumMotor.ssp (need only fmu/)
add_subdirectory(drumsim)
add_subdirectory(bench)

# No call cycles between the files of a layer (tools/check_cycles.py reads the object files).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(_layer src:drum_model fmu:RotatingDrum drumsim:drumsim_core+drumsim)
  string(REPLACE ":" ";" _pair ${_layer})
  list(GET _pair 0 _name)
  list(GET _pair 1 _targets)
  string(REPLACE "+" ";" _targets ${_targets})
  set(_objs "")
  foreach(_t IN LISTS _targets)
    list(APPEND _objs $<TARGET_OBJECTS:${_t}>)
  endforeach()
  add_test(NAME layers_${_name} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_cycles.py ${_name}
                                        ${_objs} COMMAND_EXPAND_LISTS)
endforeach()

add_subdirectory(reproduction)
