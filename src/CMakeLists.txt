# The model and its solver: a static, position-independent library with no FMI in it.
add_library(drum_model STATIC
  drum_params.c
  drum.c
  drum_rhs.c
  drum_solver.c
  drum_outputs.c
  drum_state.c
  drum_kernels.c
  drum_variants.c
  drum_mirror_ls.c
)
target_include_directories(drum_model PUBLIC ${PROJECT_SOURCE_DIR}/include
                                      PRIVATE ${SUNDIALS_INCLUDE_DIR})
target_link_libraries(drum_model PUBLIC ${SUNDIALS_STATIC_LIBS} m)
# No fused multiply-adds: Omega -> -Omega mirrors the solution to round-off (MODEL.md fact 5)
# only if x and -x go through the same roundings, and a contraction the compiler makes on one
# side of an expression and not on its mirror breaks that (with -march=native, physics_mirror
# measured 9e-8 rad against its 1e-9). Baseline x86-64 has no FMA, so this changes nothing there.
target_compile_options(drum_model PRIVATE -ffp-contract=off)
