# Host tools.
add_subdirectory(drumsim)
add_subdirectory(bench)
add_subdirectory(examples)
