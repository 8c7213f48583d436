# SPDX-License-Identifier: BSD-2-Clause
cmake_minimum_required(VERSION 3.20)
project(drumfmu VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
add_compile_options(-Wall -Wextra)
# Off by default so that a newer compiler's new warning does not stop a user's build; CI
# (tests/run_all.sh with CI=true) turns it on, so no warning gets into the tree.
option(DRUMFMU_WERROR "Treat compiler warnings as errors" OFF)
if(DRUMFMU_WERROR)
  add_compile_options(-Werror)
endif()

option(DRUMFMU_SANITIZE "Build host tools and tests with ASan and UBSan" OFF)

include(cmake/drum_model.cmake)

enable_testing()
add_subdirectory(src)
add_subdirectory(fmu)
add_subdirectory(tools)
add_subdirectory(tests)
