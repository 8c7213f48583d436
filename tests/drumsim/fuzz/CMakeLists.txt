# SPDX-License-Identifier: BSD-2-Clause
# libFuzzer targets for drumsim's parsers (scene, CSV, modelDescription.xml, SystemStructure.ssd, a zip's central directory) and for the
# model's state loader (drum_state_load, fed the bytes a master gives fmi2DeSerializeFMUstate). Built either as part
# of the main tree when its compiler supports -fsanitize=fuzzer (clang), or as a project of its own:
#   cmake -S tests/drumsim/fuzz -B build-fuzz -DCMAKE_C_COMPILER=clang && cmake --build build-fuzz
# which is what the drumsim_fuzz_build test does when the main compiler is gcc.
cmake_minimum_required(VERSION 3.20)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(drumsim_fuzz C)
  set(CMAKE_C_STANDARD 11)
  add_compile_options(-Wall -Wextra -Werror)
  get_filename_component(_top ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)
  include(${_top}/cmake/drum_model.cmake)
else()
  set(_top ${PROJECT_SOURCE_DIR})
endif()

include(CheckCSourceCompiles)
set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer)
set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
check_c_source_compiles("
#include <stddef.h>
#include <stdint.h>
int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { (void)d; (void)n; return 0; }" DRUMSIM_HAS_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)

if(DRUMSIM_HAS_LIBFUZZER)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(FUZZ_LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
  set(_ds ${_top}/tools/drumsim)
  include(${_top}/cmake/drumsim_parsers.cmake)
  set(_parsers ${DRUMSIM_PARSER_FILES})
  list(TRANSFORM _parsers PREPEND ${_ds}/)
  set(_instrument -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_library(drumsim_fuzz_parsers STATIC ${_parsers})
  target_include_directories(drumsim_fuzz_parsers PUBLIC ${_ds} ${_top}/include)
  target_compile_options(drumsim_fuzz_parsers PUBLIC ${_instrument})
  target_link_libraries(drumsim_fuzz_parsers PUBLIC PkgConfig::FUZZ_LIBXML2 m)
  # The model, compiled again from the main tree's list with the same instrumentation (SUNDIALS is
  # linked as installed, uninstrumented: the fuzzer is after the model's own reading of the bytes).
  add_library(drum_fuzz_model STATIC ${DRUM_MODEL_SOURCES})
  target_include_directories(drum_fuzz_model PUBLIC ${_top}/include PRIVATE ${SUNDIALS_INCLUDE_DIR})
  target_compile_options(drum_fuzz_model PRIVATE ${DRUM_MODEL_COMPILE_OPTIONS} PUBLIC ${_instrument})
  target_link_libraries(drum_fuzz_model PUBLIC ${SUNDIALS_STATIC_LIBS} m)
  set(_targets fuzz_scene fuzz_csv fuzz_model_description fuzz_zip_cdir fuzz_drum_state fuzz_ssd)
  set(_libs drumsim_fuzz_parsers drumsim_fuzz_parsers drumsim_fuzz_parsers drumsim_fuzz_parsers drum_fuzz_model
            drumsim_fuzz_parsers)
  foreach(_f _lib IN ZIP_LISTS _targets _libs)
    add_executable(${_f} ${_f}.c)
    target_compile_options(${_f} PRIVATE -fsanitize=fuzzer)
    target_link_options(${_f} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${_f} PRIVATE ${_lib})
  endforeach()
else()
  message(STATUS "drumsim fuzz: ${CMAKE_C_COMPILER_ID} does not support -fsanitize=fuzzer: no fuzz targets")
endif()
