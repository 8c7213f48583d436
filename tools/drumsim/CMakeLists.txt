# SPDX-License-Identifier: BSD-2-Clause
# drumsim: a standalone host that runs and verifies FMI 2.0 Co-Simulation FMUs.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)

set(DRUMFMU_PYTHON "${PROJECT_SOURCE_DIR}/.venv/bin/python" CACHE FILEPATH
    "Python of the venv with fmpy and pythonfmu (drumsim finds the FMI 2.0 XSD there; tests use it)")
get_filename_component(_drumsim_venv_bin "${DRUMFMU_PYTHON}" DIRECTORY)
get_filename_component(DRUMSIM_VENV "${_drumsim_venv_bin}" DIRECTORY)

# The parsers alone (no dlopen, no libzip): what the fuzz targets link.
include(${PROJECT_SOURCE_DIR}/cmake/drumsim_parsers.cmake)
set(DRUMSIM_PARSER_SOURCES ${DRUMSIM_PARSER_FILES})
list(TRANSFORM DRUMSIM_PARSER_SOURCES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/")
set(DRUMSIM_PARSER_SOURCES "${DRUMSIM_PARSER_SOURCES}" CACHE INTERNAL "drumsim parser sources")

add_library(drumsim_core STATIC
  ${DRUMSIM_PARSER_SOURCES}
  fmu_archive.c fmu_binary.c fmu.c slave.c plan.c master.c progress.c
  system.c system_plan.c system_master.c
  cmd_info.c cmd_validate.c cmd_run.c cmd_verify.c cmd_system.c cmd_steady.c)
target_include_directories(drumsim_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(drumsim_core PRIVATE DRUMSIM_VENV="${DRUMSIM_VENV}")
# drum_model: the steady TSS model of src/drum_tss.c, for drumsim steady
target_link_libraries(drumsim_core PUBLIC PkgConfig::LIBZIP PkgConfig::LIBXML2 ${CMAKE_DL_LIBS} drum_model m)

add_executable(drumsim cli.c)
target_link_libraries(drumsim PRIVATE drumsim_core)

if(DRUMFMU_SANITIZE)
  foreach(_t drumsim_core drumsim)
    # float-cast-overflow is not part of "undefined": an out-of-range double to int cast must fail the suite too.
    target_compile_options(${_t} PRIVATE -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                                         -fno-sanitize-recover=undefined,float-cast-overflow)
  endforeach()
  target_link_options(drumsim_core INTERFACE -fsanitize=address,undefined,float-cast-overflow)
  target_link_options(drumsim PRIVATE -fsanitize=address,undefined,float-cast-overflow)
endif()
