# SPDX-License-Identifier: BSD-2-Clause
# What building the model takes: SUNDIALS, the sources of src/ and the options they need.
# Included by the main tree and by the libFuzzer project of tests/drumsim/fuzz, which compiles
# the same sources again with its own instrumentation (and may be configured on its own, with
# clang, when the main compiler is gcc), so that the two cannot drift apart.

# SUNDIALS is linked statically so the .fmu runs where SUNDIALS is not installed. CVODE 6.x
# only: SUNDIALS 7 removed CVodeSetErrHandlerFn and changed SUNContext_Create, which
# src/drum_solver.c calls, so CMake refuses any other major version here.
# Debian's SUNDIALSConfig.cmake asks for OpenMP on behalf of nvecopenmp, which the model does not
# link; a compiler without OpenMP (clang without libomp, for the fuzz build) gets a stand-in.
if(NOT TARGET OpenMP::OpenMP_C)
  find_package(OpenMP QUIET COMPONENTS C)
  if(NOT TARGET OpenMP::OpenMP_C)
    add_library(OpenMP::OpenMP_C INTERFACE IMPORTED)
  endif()
endif()
find_package(SUNDIALS 6.0...<7.0 CONFIG REQUIRED)
set(SUNDIALS_STATIC_LIBS "")
foreach(_l cvode nvecserial sunmatrixband sunlinsolband sunnonlinsolnewton)
  if(NOT TARGET SUNDIALS::${_l}_static)
    message(FATAL_ERROR "SUNDIALS ${SUNDIALS_VERSION} has no static library ${_l} (SUNDIALS::${_l}_static)")
  endif()
  list(APPEND SUNDIALS_STATIC_LIBS SUNDIALS::${_l}_static)
endforeach()
get_target_property(SUNDIALS_INCLUDE_DIR SUNDIALS::cvode_static INTERFACE_INCLUDE_DIRECTORIES)
# GMRES serves only the study variants (src/study), which the FMU does not link.
set(SUNDIALS_sunlinsolspgmr_A SUNDIALS::sunlinsolspgmr_static)
message(STATUS "SUNDIALS ${SUNDIALS_VERSION} (static) from ${SUNDIALS_DIR}")

set(DRUM_MODEL_SOURCES
  drum_params.c
  drum_log.c
  drum.c
  drum_proj.c
  drum_rhs.c
  drum_solver.c
  drum_outputs.c
  drum_profile.c
  drum_steady.c
  drum_state.c
  drum_kernels.c
  drum_mirror_ls.c
  drum_tss.c
  drum_qs.c
)
get_filename_component(_drum_src ${CMAKE_CURRENT_LIST_DIR}/../src ABSOLUTE)
list(TRANSFORM DRUM_MODEL_SOURCES PREPEND ${_drum_src}/)

# No fused multiply-adds: Omega -> -Omega mirrors the solution to round-off (docs/model.md section 5, fact 5)
# only if x and -x go through the same roundings, and a contraction the compiler makes on one
# side of an expression and not on its mirror breaks that (with -march=native, physics_mirror
# measured 9e-8 rad against its 1e-9). Baseline x86-64 has no FMA, so this changes nothing there.
# -fno-trapping-math and -fno-math-errno let the projection stepper's loops vectorize (a select
# may then evaluate both sides, and sqrt need not set errno); neither changes a result: the model
# reads no floating-point flags and no errno.
set(DRUM_MODEL_COMPILE_OPTIONS -ffp-contract=off -fno-trapping-math -fno-math-errno)
