# The model and its solver: a static, position-independent library with no FMI in it. Its
# sources and options are listed in cmake/drum_model.cmake, which the fuzz build shares.
add_library(drum_model STATIC ${DRUM_MODEL_SOURCES})
target_include_directories(drum_model PUBLIC ${PROJECT_SOURCE_DIR}/include
                                      PRIVATE ${SUNDIALS_INCLUDE_DIR})
target_link_libraries(drum_model PUBLIC ${SUNDIALS_STATIC_LIBS} m)
target_compile_options(drum_model PRIVATE ${DRUM_MODEL_COMPILE_OPTIONS})
