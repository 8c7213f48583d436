# SPDX-License-Identifier: BSD-2-Clause
# The FMI 2.0 co-simulation glue and the RotatingDrum.fmu archive.
find_package(LibXml2 REQUIRED)

# Build-time generator: modelDescription.xml -> the glue's variable table.
add_executable(fmu_vrgen vrgen.c)
target_link_libraries(fmu_vrgen PRIVATE LibXml2::LibXml2)

set(DRUMFMU_MODEL_DESCRIPTION ${PROJECT_SOURCE_DIR}/modelDescription/modelDescription.xml
    CACHE INTERNAL "the FMU's modelDescription.xml")
set(DRUMFMU_VR_TABLE ${CMAKE_CURRENT_BINARY_DIR}/generated/fmu_vr_table.c CACHE INTERNAL
    "variable table generated from modelDescription.xml")
add_custom_command(
  OUTPUT ${DRUMFMU_VR_TABLE}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND fmu_vrgen ${DRUMFMU_MODEL_DESCRIPTION} ${DRUMFMU_VR_TABLE}
  DEPENDS fmu_vrgen ${DRUMFMU_MODEL_DESCRIPTION}
  COMMENT "Generating the value-reference table from modelDescription.xml"
  VERBATIM)
add_custom_target(fmu_vr_table DEPENDS ${DRUMFMU_VR_TABLE})

# The binaries folder is named for the platform (FMI 2.0, section 2.4: linux64, win64, darwin64, ...).
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  set(_os linux)
elseif(CMAKE_SYSTEM_NAME STREQUAL "Windows")
  set(_os win)
elseif(CMAKE_SYSTEM_NAME STREQUAL "Darwin")
  set(_os darwin)
else()
  message(FATAL_ERROR "FMI 2.0 names no binaries folder for ${CMAKE_SYSTEM_NAME}")
endif()
math(EXPR _bits "8 * ${CMAKE_SIZEOF_VOID_P}")
set(DRUMFMU_PLATFORM ${_os}${_bits} CACHE INTERNAL "the FMU's binaries folder (FMI 2.0 platform name)")

set(_stage ${CMAKE_CURRENT_BINARY_DIR}/stage)
add_library(RotatingDrum SHARED
  # entry points: the fmi2 functions, each delegating to the services below
  fmu_lifecycle.c
  fmu_values.c
  fmu_cosim.c
  fmu_fmustate.c
  fmu_unsupported.c
  # services, none of which calls back into a file that calls it
  fmu_instance.c
  fmu_model.c
  fmu_snapshot.c
  fmu_serialize.c
  fmu_log.c
  fmu_state.c
  fmu_clock.c
  fmu_resource.c
  ${DRUMFMU_VR_TABLE})
add_dependencies(RotatingDrum fmu_vr_table)
target_include_directories(RotatingDrum PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(RotatingDrum PRIVATE DRUMFMU_BUILDING_FMU)
# drum_model and SUNDIALS are linked in whole and hidden: the only dynamic symbols are the
# fmi2 functions (exports.map), and the only shared libraries needed are libc and libm.
target_link_libraries(RotatingDrum PRIVATE drum_model)
target_link_options(RotatingDrum PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map
  -Wl,--exclude-libs,ALL
  -Wl,-z,defs
  -Wl,--as-needed)
set_target_properties(RotatingDrum PROPERTIES
  PREFIX ""
  OUTPUT_NAME RotatingDrum
  C_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${_stage}/binaries/${DRUMFMU_PLATFORM}
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)

# The archive: the layout FMI 2.0 prescribes, zipped from the staging directory.
set(DRUMFMU_FMU ${PROJECT_BINARY_DIR}/RotatingDrum.fmu CACHE INTERNAL "the packaged FMU")
find_program(DRUMFMU_ZIP zip)
if(DRUMFMU_ZIP)
  set(_pack ${DRUMFMU_ZIP} -q -X -r ${DRUMFMU_FMU} modelDescription.xml binaries documentation)
else()
  set(_pack ${CMAKE_COMMAND} -E tar cf ${DRUMFMU_FMU} --format=zip modelDescription.xml binaries documentation)
endif()
add_custom_command(
  OUTPUT ${DRUMFMU_FMU}
  COMMAND ${CMAKE_COMMAND} -E rm -f ${DRUMFMU_FMU}
  COMMAND ${CMAKE_COMMAND} -E copy ${DRUMFMU_MODEL_DESCRIPTION} ${_stage}/modelDescription.xml
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/documentation/index.html
          ${_stage}/documentation/index.html
  COMMAND ${_pack}
  WORKING_DIRECTORY ${_stage}
  DEPENDS RotatingDrum ${DRUMFMU_MODEL_DESCRIPTION} ${CMAKE_CURRENT_SOURCE_DIR}/documentation/index.html
  COMMENT "Packaging RotatingDrum.fmu"
  VERBATIM)
add_custom_target(RotatingDrum_fmu ALL DEPENDS ${DRUMFMU_FMU})
