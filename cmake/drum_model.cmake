# What building the model takes: SUNDIALS, the sources of src/ and the options they need.
# Included by the main tree and by the libFuzzer project of tests/drumsim/fuzz, which compiles
# the same sources again with its own instrumentation (and may be configured on its own, with
# clang, when the main compiler is gcc), so that the two cannot drift apart.

# SUNDIALS is linked statically so the .fmu runs where SUNDIALS is not installed.
set(_sundials_libs cvode nvecserial sunmatrixband sunlinsolband sunnonlinsolnewton)
set(SUNDIALS_STATIC_LIBS "")
foreach(_l IN LISTS _sundials_libs)
  find_library(SUNDIALS_${_l}_A NAMES libsundials_${_l}.a REQUIRED)
  list(APPEND SUNDIALS_STATIC_LIBS ${SUNDIALS_${_l}_A})
endforeach()
find_path(SUNDIALS_INCLUDE_DIR cvode/cvode.h REQUIRED)
# GMRES serves only the study variants (src/study), which the FMU does not link.
find_library(SUNDIALS_sunlinsolspgmr_A NAMES libsundials_sunlinsolspgmr.a REQUIRED)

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
)
get_filename_component(_drum_src ${CMAKE_CURRENT_LIST_DIR}/../src ABSOLUTE)
list(TRANSFORM DRUM_MODEL_SOURCES PREPEND ${_drum_src}/)

# No fused multiply-adds: Omega -> -Omega mirrors the solution to round-off (MODEL.md fact 5)
# only if x and -x go through the same roundings, and a contraction the compiler makes on one
# side of an expression and not on its mirror breaks that (with -march=native, physics_mirror
# measured 9e-8 rad against its 1e-9). Baseline x86-64 has no FMA, so this changes nothing there.
set(DRUM_MODEL_COMPILE_OPTIONS -ffp-contract=off)
