# Host tools.
add_subdirectory(examples) # the companion FMUs and DrumMotor.ssp (need only fmu/)
add_subdirectory(drumsim)
add_subdirectory(bench)
