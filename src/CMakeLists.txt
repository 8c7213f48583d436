# SPDX-License-Identifier: BSD-2-Clause
# The model and its solver: a static, position-independent library with no FMI in it. Its
# sources and options are listed in cmake/drum_model.cmake, which the fuzz build shares.
add_library(drum_model STATIC ${DRUM_MODEL_SOURCES})
target_include_directories(drum_model PUBLIC ${PROJECT_SOURCE_DIR}/include
                                      PRIVATE ${SUNDIALS_INCLUDE_DIR})
target_link_libraries(drum_model PUBLIC ${SUNDIALS_STATIC_LIBS} m)
target_compile_options(drum_model PRIVATE ${DRUM_MODEL_COMPILE_OPTIONS})

# The CVODE variants of the work-precision study: linked by tools/bench, never by the FMU.
add_library(drum_study STATIC study/drum_variants.c)
target_include_directories(drum_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/study PRIVATE ${SUNDIALS_INCLUDE_DIR})
target_link_libraries(drum_study PUBLIC drum_model ${SUNDIALS_sunlinsolspgmr_A})
target_compile_options(drum_study PRIVATE ${DRUM_MODEL_COMPILE_OPTIONS})
