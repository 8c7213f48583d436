# SPDX-License-Identifier: BSD-2-Clause
# drumsim's tests: parsers (unit), the master against the Tiny fixture FMU, broken inputs, the
# RotatingDrum scenes, agreement with fmpy on a pythonfmu-generated FMU and on RotatingDrum.fmu,
# libFuzzer runs of the parsers and, optionally, the whole suite again under ASan and UBSan.
set(_src ${CMAKE_CURRENT_SOURCE_DIR})
set(_fx ${CMAKE_CURRENT_BINARY_DIR}/fixtures)
set(_drumsim $<TARGET_FILE:drumsim>)
set(_expect sh ${_src}/expect.sh)
find_program(DRUMSIM_PYTHON3 NAMES python3 python)

# ---- unit tests of the parsers
add_executable(test_drumsim_parsers test_parsers.c)
target_link_libraries(test_drumsim_parsers PRIVATE drumsim_core testkit)
# The test counts the strcmp calls of the code under test, to bound its work without timing it.
target_link_options(test_drumsim_parsers PRIVATE -Wl,--wrap=strcmp)
if(DRUMFMU_SANITIZE)
  target_compile_options(test_drumsim_parsers PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                      -fno-sanitize-recover=undefined)
endif()

set(_locales ${DRUMFMU_TEST_LOCALES}) # made in tests/CMakeLists.txt
add_test(NAME drumsim_unit_parsers COMMAND test_drumsim_parsers)
# The decimal-comma case on its own: skipped (77) where no de_DE.UTF-8 locale can be made.
add_test(NAME drumsim_unit_parsers_locale COMMAND test_drumsim_parsers --locale)
set_tests_properties(drumsim_unit_parsers_locale PROPERTIES ENVIRONMENT "LOCPATH=${_locales}" SKIP_RETURN_CODE 77)

# ---- the Tiny fixture FMU and its broken variants, packed with cmake's own zip writer
function(drumsim_fixture_so target)
  add_library(${target} SHARED fixtures/tiny_fmu.c)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(${target} PRIVATE m)
  set_target_properties(${target} PROPERTIES PREFIX "" OUTPUT_NAME Tiny C_VISIBILITY_PRESET hidden
                                             LIBRARY_OUTPUT_DIRECTORY ${_fx}/${target})
endfunction()
drumsim_fixture_so(drumsim_tiny_so)
drumsim_fixture_so(drumsim_tiny_nofunc_so)
target_compile_definitions(drumsim_tiny_nofunc_so PRIVATE TINY_OMIT_FUNCTIONS)

set(_fixture_fmus "")
# drumsim_pack(NAME XML SO): NAME.fmu holding XML as modelDescription.xml and SO (or no binary).
function(drumsim_pack name xml so)
  set(stage ${_fx}/stage_${name})
  set(cmds COMMAND ${CMAKE_COMMAND} -E rm -rf ${stage} ${_fx}/${name}.fmu
           COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/binaries/linux64 ${stage}/resources
           COMMAND ${CMAKE_COMMAND} -E copy ${xml} ${stage}/modelDescription.xml)
  set(deps ${xml})
  if(so)
    list(APPEND cmds COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:${so}> ${stage}/binaries/linux64/Tiny.so)
    list(APPEND deps ${so})
  endif()
  add_custom_command(OUTPUT ${_fx}/${name}.fmu ${cmds}
    COMMAND ${CMAKE_COMMAND} -E chdir ${stage}
            ${CMAKE_COMMAND} -E tar cf ${_fx}/${name}.fmu --format=zip modelDescription.xml binaries resources
    DEPENDS ${deps} COMMENT "Packing the fixture ${name}.fmu" VERBATIM)
  set(_fixture_fmus ${_fixture_fmus} ${_fx}/${name}.fmu PARENT_SCOPE)
endfunction()
drumsim_pack(tiny ${_src}/fixtures/tiny.xml drumsim_tiny_so)
drumsim_pack(nofunc ${_src}/fixtures/tiny.xml drumsim_tiny_nofunc_so)
drumsim_pack(nobinary ${_src}/fixtures/tiny.xml "")
drumsim_pack(md_malformed ${_src}/fixtures/md_malformed.xml drumsim_tiny_so)
drumsim_pack(md_no_structure ${_src}/fixtures/md_no_structure.xml drumsim_tiny_so)
drumsim_pack(md_dup_vr ${_src}/fixtures/md_dup_vr.xml drumsim_tiny_so)
drumsim_pack(md_bad_dep ${_src}/fixtures/md_bad_dep.xml drumsim_tiny_so)
add_custom_target(drumsim_test_fixtures ALL DEPENDS ${_fixture_fmus})
set(_tiny ${_fx}/tiny.fmu)

# ---- commands that must succeed
add_test(NAME drumsim_validate_tiny COMMAND ${_expect} ok "0 errors, 0 warnings" ${_drumsim} validate ${_tiny})
add_test(NAME drumsim_info_tiny COMMAND ${_expect} ok "angle +0.5235987756 rad \\(30 deg\\)" ${_drumsim} info ${_tiny})
add_test(NAME drumsim_run_log_calls COMMAND ${_expect} ok "fmi2SetReal[(]vr=[[]4[]], value=[[]0.5[]][)]"
         ${_drumsim} run ${_tiny} --set u=0.5 --stop-time 0.2 --log-fmi-calls)
# A Real far beyond an int's range: set_one cast every value to int (undefined; the sanitize suite
# builds with float-cast-overflow).
add_test(NAME drumsim_run_huge_real COMMAND ${_expect} ok "fmi2SetReal[(]vr=[[]3[]], value=[[]1[.]0*1e[+]300[]][)]"
         ${_drumsim} run ${_tiny} --set fail_at=1e300 --stop-time 0.2 --log-fmi-calls)
# A reference with no column besides time compared nothing, and verify said PASSED.
add_test(NAME drumsim_verify_nothing_compared COMMAND ${_expect} findings "FAIL  the reference has only a time column: nothing to compare"
         ${_drumsim} verify ${_tiny} --reference ${_src}/fixtures/only_time.csv)
add_test(NAME drumsim_validate_findings COMMAND ${_expect} findings "valueReference 0 of Real variable 'x0'.*already used by 'T'"
         ${_drumsim} validate ${_fx}/md_dup_vr.fmu)
# An output that depends directly on a parameter: the dependency on the input u passes, T does not.
add_test(NAME drumsim_validate_output_dependency COMMAND ${_expect} findings
         "index=6 [(]'x'[)] depends on 'T' [(]index 1[)], which is neither an input nor a continuous state"
         ${_drumsim} validate ${_fx}/md_bad_dep.fmu)

# ---- broken inputs: each a clear one-line error and a non-zero exit, never a crash
set(_fix ${_src}/fixtures)
function(drumsim_broken name regex)
  add_test(NAME drumsim_broken_${name} COMMAND ${_expect} fail "${regex}" ${_drumsim} ${ARGN})
endfunction()
drumsim_broken(truncated "not a readable zip archive"
  run ${_fix}/truncated.fmu)
drumsim_broken(zip_slip "'../escaped.txt' climbs out of the FMU.*zip slip"
  run ${_fix}/zip_slip.fmu)
drumsim_broken(absolute_path "'/tmp/drumsim-abs-path.txt' has an absolute path"
  run ${_fix}/abs_path.fmu)
drumsim_broken(absurd_size "declares 3758096384 bytes, an absurd size"
  run ${_fix}/absurd_size.fmu)
drumsim_broken(csize_beyond "entry 'resources/data.bin' declares 4294967280 compressed bytes, more than the archive's [0-9]+ bytes"
  run ${_fix}/csize_beyond.fmu)
# Each entry's header and data must lie before the central directory, apart from the others'; only
# the compressed sizes summed were checked, so these three ran with exit 0 and two more gave libzip's
# "Invalid argument" and "Zip archive inconsistent".
drumsim_broken(csize_past_end "entry 'resources/data.bin' declares 163 compressed bytes from offset [0-9]+, which run 157 bytes past the start of the central directory"
  run ${_fix}/csize_past_end.fmu)
drumsim_broken(csize_into_cd "entry 'resources/data.bin' declares 46 compressed bytes from offset [0-9]+, which run 40 bytes past the start of the central directory"
  run ${_fix}/csize_into_cd.fmu)
drumsim_broken(csize_into_next "entries 'modelDescription.xml' and 'resources/data.bin' overlap"
  run ${_fix}/csize_into_next.fmu)
drumsim_broken(csize_wraps "entry 'resources/data.bin' declares 18446744073709551516 compressed bytes, more than the archive's [0-9]+ bytes"
  run ${_fix}/csize_wraps.fmu)
drumsim_broken(offset_past_end "entry 'resources/data.bin' has its local header at offset [0-9]+, which does not end before the central directory"
  run ${_fix}/offset_past_end.fmu)
# zip64: libzip reads it (drumsim_info_zip64); a damaged zip64 field was reported as "No such file".
add_test(NAME drumsim_info_zip64 COMMAND ${_expect} ok "angle +0.5235987756 rad \\(30 deg\\)" ${_drumsim} info ${_fix}/zip64.fmu)
drumsim_broken(zip64_no_extra "entry 2 'resources/data.bin' marks its size, compressed size and local header offset as zip64 [(]0xFFFFFFFF[)] but has no zip64 extra field with their values"
  run ${_fix}/zip64_no_extra.fmu)
drumsim_broken(zip64_short_extra "entry 2 'resources/data.bin' marks .* as zip64 [(]0xFFFFFFFF[)], so its zip64 extra field should hold 24 bytes, but it holds 8"
  run ${_fix}/zip64_short_extra.fmu)
drumsim_broken(zip64_no_locator "end of central directory record at offset [0-9]+ marks .* as zip64 .* but no zip64 end of central directory locator precedes it"
  run ${_fix}/zip64_no_locator.fmu)
drumsim_broken(zip64_bad_locator "zip64 end of central directory locator at offset [0-9]+ points to offset 16, where there is no zip64 end of central directory record"
  run ${_fix}/zip64_bad_locator.fmu)
# An end record in the archive comment must not steer the checks off the central directory that
# libzip reads (bypass passed them), nor a comment that merely looks like one refuse a valid
# archive; Go's longer zip64 extra fields are valid (both were refused).
drumsim_broken(bypass "entries 'modelDescription.xml' and 'resources/data.bin' overlap"
  run ${_fix}/bypass.fmu)
add_test(NAME drumsim_info_comment_sig COMMAND ${_expect} ok "angle +0.5235987756 rad \\(30 deg\\)" ${_drumsim} info ${_fix}/comment_sig.fmu)
add_test(NAME drumsim_info_zip64_long_extra
         COMMAND ${_expect} ok "angle +0.5235987756 rad \\(30 deg\\)" ${_drumsim} info ${_fix}/zip64_long_extra.fmu)
# The cases too large to commit: a declared central directory of 2 GiB, a FIFO, 65539 entries.
if(DRUMSIM_PYTHON3)
  add_test(NAME drumsim_hostile_archives
           COMMAND ${DRUMSIM_PYTHON3} ${_src}/hostile_archives.py ${_drumsim} ${_fix}/make_zip_fixtures.py
                   ${CMAKE_CURRENT_BINARY_DIR}/work_hostile)
  set_tests_properties(drumsim_hostile_archives PROPERTIES TIMEOUT 180)
else()
  drumfmu_skipped_test(drumsim_hostile_archives "no python3 on this machine")
endif()
drumsim_broken(symlink "'resources/link' is a symbolic link"
  run ${_fix}/symlink.fmu)
drumsim_broken(md_malformed "modelDescription.xml line [0-9]+: malformed XML"
  run ${_fx}/md_malformed.fmu)
drumsim_broken(md_no_structure "<ModelStructure> is missing"
  run ${_fx}/md_no_structure.fmu)
drumsim_broken(md_dup_vr "valueReference 0 of Real variable 'x0'.*already used by 'T'"
  run ${_fx}/md_dup_vr.fmu)
drumsim_broken(missing_binary "has no binaries/linux64/Tiny.so"
  run ${_fx}/nobinary.fmu)
drumsim_broken(missing_function "lacks 2 fmi2 functions: fmi2DoStep, fmi2GetRealStatus"
  run ${_fx}/nofunc.fmu)
drumsim_broken(csv_bad_number "bad_number.csv line 3, column 'u': '0,5' is not a number"
  run ${_tiny} --input-file ${_fix}/bad_number.csv)
drumsim_broken(csv_non_monotonic "non_monotonic.csv line 4: time 1 is before the previous row's 2"
  run ${_tiny} --input-file ${_fix}/non_monotonic.csv)
drumsim_broken(unknown_set "--set: the FMU has no variable 'Q': expected one of T, x0, angle"
  run ${_tiny} --set Q=1)
drumsim_broken(out_of_range "angle = 100 deg is out of range: expected 0 deg <= angle <= 90 deg"
  run ${_tiny} --set angle=100deg)
drumsim_broken(wrong_unit "unit 'mm' in '3mm' is not a unit of 'T': expected one of s"
  run ${_tiny} --set T=3mm)
drumsim_broken(not_settable "'x' [(]causality output.*cannot be set"
  run ${_tiny} --set x=1)
drumsim_broken(bad_scene "bad.scene line 5: input 'u': input signal 'stpes 0"
  run ${_tiny} --scene ${_fix}/bad.scene)
drumsim_broken(missing_scene "cannot open 'nothere.scene'"
  run ${_tiny} --scene nothere.scene)
drumsim_broken(missing_fmu "cannot open FMU 'nothere.fmu'"
  run nothere.fmu)
drumsim_broken(do_step_discard "fmi2DoStep[(]t=0.5 s, h=0.1.*last successful time 0.5 s.*fmi2Discard.*would pass fail_at = 0.55"
  run ${_tiny} --set fail_at=0.55 --output-file ${CMAKE_CURRENT_BINARY_DIR}/discard.csv)
drumsim_broken(step_overflow "--step: time '1e308h' is too large to hold in seconds: expected a finite time"
  run ${_tiny} --step 1e308h --stop-time 1)
drumsim_broken(run_overflow "the run from -1e[+]?308 s to 1e[+]?308 s is longer than a double holds"
  run ${_tiny} --start-time -1e308 --stop-time 1e308)
drumsim_broken(grid_mismatch "output interval 0.25 s is not a whole multiple of the communication step 0.1"
  run ${_tiny} --output-interval 0.25)
drumsim_broken(unknown_option "unknown option '--frobnicate'"
  run ${_tiny} --frobnicate)
# The reference table was not freed when its times were bad: LeakSanitizer (the sanitize suite) caught it.
drumsim_broken(verify_bad_reference_time "non_monotonic.csv line 4: time 1 is before the previous row's 2"
  verify ${_tiny} --reference ${_fix}/non_monotonic.csv)
drumsim_broken(verify_no_scene "verify runs the scene stored beside the reference"
  verify ${_tiny} --reference ${_fix}/orphan_ref.csv)

# An FMU that crashes the process: drumsim cannot survive it, but its temporary folder must go.
if(NOT DRUMFMU_SANITIZE)
  add_test(NAME drumsim_crash_cleanup
           COMMAND sh -c "d='${CMAKE_CURRENT_BINARY_DIR}/crash-tmp'; rm -rf \"$d\" && mkdir -p \"$d\" && TMPDIR=\"$d\" '${_drumsim}' run '${_tiny}' --set fail_at=-1 --output-file /dev/null; rc=$?; left=$(ls -A \"$d\"); echo \"exit $rc, left in TMPDIR: [$left]\"; [ $rc -gt 128 ] && [ -z \"$left\" ]")
endif()

# SIGTERM outside the simulation loop: the handler only set a flag the loop checks, so drumsim
# ignored it while unpacking, parsing and validating.
add_test(NAME drumsim_signal_while_loading
         COMMAND sh ${_src}/signal_while_loading.sh ${_drumsim} ${_tiny} ${CMAKE_CURRENT_BINARY_DIR}/signal-loading)
set_tests_properties(drumsim_signal_while_loading PROPERTIES TIMEOUT 60) # before the fix it could block on the FIFO

# ---- the master's arithmetic against exact predictions (standard-library Python)
if(DRUMSIM_PYTHON3)
  foreach(_case grid output_interval partial_step scene verify locale)
    add_test(NAME drumsim_tiny_${_case}
             COMMAND ${DRUMSIM_PYTHON3} ${_src}/check_tiny.py ${_case} --drumsim ${_drumsim} --fmu ${_tiny}
                     --work ${CMAKE_CURRENT_BINARY_DIR}/work_${_case} --locale-dir ${_locales})
  endforeach()
  set_tests_properties(drumsim_tiny_locale PROPERTIES SKIP_RETURN_CODE 77)
else()
  foreach(_case grid output_interval partial_step scene verify locale)
    drumfmu_skipped_test(drumsim_tiny_${_case} "no python3 on this machine")
  endforeach()
endif()

# ---- RotatingDrum.fmu: validation, info, every shipped scene (first seconds only)
if(TARGET RotatingDrum_fmu AND DEFINED DRUMFMU_FMU)
  set(_drum ${DRUMFMU_FMU})
  add_test(NAME drumsim_validate_rotatingdrum COMMAND ${_expect} ok "0 errors" ${_drumsim} validate ${_drum})
  add_test(NAME drumsim_info_rotatingdrum COMMAND ${_expect} ok "theta_start +0.6108652382 rad \\(35 deg\\)" ${_drumsim} info ${_drum})
  add_test(NAME drumsim_scenes_rotatingdrum
           COMMAND sh ${_src}/run_scenes.sh ${_drumsim} ${_drum} ${PROJECT_SOURCE_DIR}/tools/scenes
                   ${CMAKE_CURRENT_BINARY_DIR}/scenes)
  # The progress bar: drawn on a terminal once a run lasts over a second, never into a pipe.
  find_program(DRUMSIM_SCRIPT script)
  if(DRUMSIM_SCRIPT)
    add_test(NAME drumsim_progress_bar
             COMMAND sh ${_src}/progress_bar.sh ${DRUMSIM_SCRIPT} ${_drumsim} ${_drum} ${CMAKE_CURRENT_BINARY_DIR}/progress)
  else()
    drumfmu_skipped_test(drumsim_progress_bar "no script(1) on this machine (util-linux) to give drumsim a terminal")
  endif()
  # --display: values in display units, and the unit in every column header.
  add_test(NAME drumsim_run_display_headers
           COMMAND ${_expect} ok "^\"time \\[s\\]\",\"theta \\[deg\\]\",\"flux \\[m2/s\\]\",.*\"flowing \\[1\\]\",.*\"depth \\[mm\\]\",\"inertia \\[kg.m2\\]\"$"
                   ${_drumsim} run ${_drum} --stop-time 1 --display)
  add_test(NAME drumsim_run_display_values
           COMMAND ${_expect} ok "^0,29\\.9999999999999[0-9]*,0$"
                   ${_drumsim} run ${_drum} --stop-time 1 --display --output theta,flux)
  add_test(NAME drumsim_broken_refine_grid
           COMMAND ${_expect} fail "refine 0.0030000000000000001 s is not the communication step 0.01 s over a whole number"
                   ${_drumsim} run ${_drum} --stop-time 1 --step 0.01 --refine 0.003)
  add_test(NAME drumsim_broken_refine_on
           COMMAND ${_expect} fail "refine_on 'bogus': the FMU has no such variable: expected a numeric output such as theta"
                   ${_drumsim} run ${_drum} --stop-time 1 --step 0.1 --refine 0.01 --refine-on bogus)
  # fmi2SetupExperiment's tolerance sets rtol unless the host set rtol; out of rtol's range it is refused with a warning.
  add_test(NAME drumsim_tolerance_sets_rtol COMMAND ${_expect} ok "^0\\.02,0\\.0001$"
           ${_drumsim} run ${_drum} --stop-time 0.02 --output rtol --tolerance 1e-4)
  add_test(NAME drumsim_tolerance_yields_to_rtol COMMAND ${_expect} ok "^0\\.02,1e-08$"
           ${_drumsim} run ${_drum} --stop-time 0.02 --output rtol --tolerance 1e-4 --set rtol=1e-8)
  add_test(NAME drumsim_tolerance_out_of_range
           COMMAND ${_expect} ok "tolerance = 0\\.5 is outside rtol's range \\[1e-14, 0\\.1\\]; rtol stays 1e-06"
           ${_drumsim} run ${_drum} --stop-time 0.02 --output rtol --tolerance 0.5)
  if(DRUMSIM_PYTHON3)
    add_test(NAME drumsim_hysteresis_scene
             COMMAND ${DRUMSIM_PYTHON3} ${_src}/check_hysteresis.py --drumsim ${_drumsim} --fmu ${_drum}
                     --scene ${PROJECT_SOURCE_DIR}/tools/scenes/hysteresis.scene --work ${CMAKE_CURRENT_BINARY_DIR}/work_hysteresis)
  else()
    drumfmu_skipped_test(drumsim_hysteresis_scene "no python3 on this machine")
  endif()
  add_test(NAME drumsim_broken_drum_range COMMAND ${_expect} fail "W = 20000 mm is out of range: expected 0 mm <= W <= 10000 mm"
           ${_drumsim} run ${_drum} --set W=20000mm)
endif()

# ---- agreement with fmpy, on a pythonfmu-generated FMU and on RotatingDrum.fmu
set(_have_venv FALSE)
if(EXISTS "${DRUMFMU_PYTHON}")
  execute_process(COMMAND "${DRUMFMU_PYTHON}" -c "import fmpy, pythonfmu, numpy, matplotlib"
                  RESULT_VARIABLE _venv_rc OUTPUT_QUIET ERROR_QUIET)
  if(_venv_rc EQUAL 0)
    set(_have_venv TRUE)
  endif()
endif()
if(_have_venv)
  add_test(NAME drumsim_pythonfmu_vs_fmpy
           COMMAND "${DRUMFMU_PYTHON}" ${_src}/agree_with_fmpy.py pythonfmu --drumsim ${_drumsim}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/work_pythonfmu)
  # The embedded Python of a pythonfmu FMU keeps its allocations to the end of the process.
  set_tests_properties(drumsim_pythonfmu_vs_fmpy PROPERTIES
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${_src}/lsan.supp:print_suppressions=0")
  # No --preload, PYTHONHOME or PYTHONPATH: drumsim finds the venv's libpython itself.
  add_test(NAME drumsim_pythonfmu_autoload
           COMMAND "${DRUMFMU_PYTHON}" ${_src}/check_pythonfmu_autoload.py --drumsim ${_drumsim}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/work_pythonfmu_autoload)
  set_tests_properties(drumsim_pythonfmu_autoload PROPERTIES SKIP_RETURN_CODE 77
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${_src}/lsan.supp:print_suppressions=0")
  if(TARGET RotatingDrum_fmu AND DEFINED DRUMFMU_FMU)
    add_test(NAME drumsim_rotatingdrum_vs_fmpy
             COMMAND "${DRUMFMU_PYTHON}" ${_src}/agree_with_fmpy.py rotatingdrum --drumsim ${_drumsim}
                     --work ${CMAKE_CURRENT_BINARY_DIR}/work_drum --fmu ${DRUMFMU_FMU})
    set_tests_properties(drumsim_rotatingdrum_vs_fmpy PROPERTIES TIMEOUT 600)
    # The main job's picture: refined avalanches sampled alike, on their grids, mean flux Omega R^2/2.
    add_test(NAME drumsim_default_scene_peaks
             COMMAND "${DRUMFMU_PYTHON}" ${_src}/check_default_scene.py --drumsim ${_drumsim} --fmu ${DRUMFMU_FMU}
                     --scene ${PROJECT_SOURCE_DIR}/tools/scenes/default.scene --work ${CMAKE_CURRENT_BINARY_DIR}/work_default
                     --python "${DRUMFMU_PYTHON}" --plot ${PROJECT_SOURCE_DIR}/tools/plot_drum.py)
    add_test(NAME drumsim_plot_rotatingdrum
             COMMAND sh -c "'${_drumsim}' run '${DRUMFMU_FMU}' --stop-time 10 --step 0.05 --set Omega=0.05 --output-file drum_plot.csv && '${DRUMFMU_PYTHON}' '${PROJECT_SOURCE_DIR}/tools/plot_drum.py' drum_plot.csv drum_plot.png && test -s drum_plot.png"
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  # The XSD found in the venv's fmpy at run time catches what the rules alone do not check.
  add_test(NAME drumsim_validate_xsd COMMAND ${_expect} findings "XSD line 6: .*attribute 'canFly' is not allowed"
           ${_drumsim} validate ${_src}/fixtures/schema_error)
  add_test(NAME drumsim_plot_missing_columns
           COMMAND sh -c "'${_drumsim}' run '${_tiny}' --output-file tiny_plot.csv && '${DRUMFMU_PYTHON}' '${PROJECT_SOURCE_DIR}/tools/plot_drum.py' tiny_plot.csv tiny_plot.png 2>&1 | grep -q \"has no column 'theta'\" && test -s tiny_plot.png"
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
else()
  foreach(_t drumsim_pythonfmu_vs_fmpy drumsim_pythonfmu_autoload drumsim_rotatingdrum_vs_fmpy drumsim_default_scene_peaks
             drumsim_plot_rotatingdrum drumsim_validate_xsd drumsim_plot_missing_columns)
    drumfmu_skipped_test(${_t} "no venv with fmpy, pythonfmu, numpy and matplotlib at ${DRUMFMU_PYTHON} (run tools/setup.sh)")
  endforeach()
endif()

# ---- libFuzzer: the parsers and the model's state loader, a short bounded run each, seeded from
# corpus/ (committed). fuzz_state runs fuzz_drum_state, the model's drum_state_load, hence no drumsim_ prefix.
set(_fuzzers fuzz_scene fuzz_csv fuzz_model_description fuzz_zip_cdir fuzz_drum_state fuzz_ssd)
set(_corpora scene csv model_description zip_cdir drum_state ssd)
set(_fuzz_tests drumsim_fuzz_scene drumsim_fuzz_csv drumsim_fuzz_model_description drumsim_fuzz_zip_cdir fuzz_state
                drumsim_fuzz_ssd)
if(CMAKE_C_COMPILER_ID MATCHES "Clang")
  add_subdirectory(fuzz)
  set(_fuzz_bin ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
  set(_fuzz_fixture "")
else()
  find_program(DRUMSIM_CLANG clang)
  if(DRUMSIM_CLANG)
    # The main compiler cannot build libFuzzer targets: a separate clang build of fuzz/ does.
    set(_fuzz_bin ${CMAKE_CURRENT_BINARY_DIR}/fuzz-clang)
    add_test(NAME drumsim_fuzz_build
             COMMAND sh -c "'${CMAKE_COMMAND}' -S '${_src}/fuzz' -B '${_fuzz_bin}' -DCMAKE_C_COMPILER='${DRUMSIM_CLANG}' -DCMAKE_BUILD_TYPE=RelWithDebInfo >'${_fuzz_bin}.log' 2>&1 && '${CMAKE_COMMAND}' --build '${_fuzz_bin}' -j2 >>'${_fuzz_bin}.log' 2>&1 || { cat '${_fuzz_bin}.log'; exit 1; }")
    set_tests_properties(drumsim_fuzz_build PROPERTIES FIXTURES_SETUP drumsim_fuzzers TIMEOUT 600 LABELS fuzz)
    set(_fuzz_fixture drumsim_fuzzers)
  else()
    foreach(_t drumsim_fuzz_build ${_fuzz_tests})
      drumfmu_skipped_test(${_t} "no clang on this machine for the libFuzzer builds (tools/setup.sh installs it)")
    endforeach()
  endif()
endif()
if(DEFINED _fuzz_bin)
  foreach(_f _c _t IN ZIP_LISTS _fuzzers _corpora _fuzz_tests)
    add_test(NAME ${_t}
             COMMAND sh ${_src}/run_fuzz.sh ${_fuzz_bin}/${_f} ${CMAKE_CURRENT_BINARY_DIR}/fuzz-scratch/${_c}
                     ${_src}/corpus/${_c})
    set_tests_properties(${_t} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS fuzz)
    if(_fuzz_fixture)
      set_tests_properties(${_t} PROPERTIES FIXTURES_REQUIRED ${_fuzz_fixture})
    endif()
  endforeach()
endif()
# The state seeds are states the model saved (drum_state_seeds write corpus/drum_state makes them
# again); this checks, with or without clang, that they still load, so that a change of the
# format cannot leave fuzz_state passing on seeds refused at the header.
add_executable(drum_state_seeds fuzz/drum_state_seeds.c)
target_link_libraries(drum_state_seeds PRIVATE drum_model)
add_test(NAME fuzz_state_seeds COMMAND drum_state_seeds check ${_src}/corpus/drum_state)
set_tests_properties(fuzz_state_seeds PROPERTIES LABELS fuzz TIMEOUT 60)

# ---- the same drumsim tests again, built with -DDRUMFMU_SANITIZE=ON (ASan + UBSan) in a second
# build tree. By hand: cmake -S . -B build-asan -DDRUMFMU_SANITIZE=ON && cmake --build build-asan
#                      && ctest --test-dir build-asan -R drumsim
if(NOT DRUMFMU_SANITIZE)
  set(_san ${CMAKE_BINARY_DIR}/drumsim-sanitize)
  set(_san_targets drumsim test_drumsim_parsers drumsim_test_fixtures)
  if(TARGET test_locale_de)
    list(APPEND _san_targets test_locale_de)
  endif()
  if(TARGET RotatingDrum_fmu)
    list(APPEND _san_targets RotatingDrum_fmu)
  endif()
  if(TARGET DrumMotor_ssp) # drumsim_system*: drumsim system on DrumMotor.ssp (tests/system)
    list(APPEND _san_targets DrumMotor_ssp)
  endif()
  list(JOIN _san_targets " " _san_targets_str)
  add_test(NAME drumsim_sanitize
           COMMAND sh ${_src}/sanitize_suite.sh ${CMAKE_COMMAND} ${PROJECT_SOURCE_DIR} ${_san} ${CMAKE_C_COMPILER}
                   ${CMAKE_BUILD_TYPE} ${DRUMFMU_PYTHON} "${_san_targets_str}" ${CMAKE_CTEST_COMMAND})
  # About half a minute on 2 cores; `ctest -LE slow` leaves it out.
  set_tests_properties(drumsim_sanitize PROPERTIES TIMEOUT 1200 RUN_SERIAL TRUE LABELS "drumsim;sanitize;slow")
endif()

# ---- drumsim steady: the steady TSS model's tables (no FMU), and its bad input
if(DRUMSIM_PYTHON3)
  add_test(NAME drumsim_steady COMMAND ${DRUMSIM_PYTHON3} ${_src}/check_steady.py ${_drumsim})
endif()
add_test(NAME drumsim_steady_bound COMMAND ${_expect} fail "W = 0[.]004 m: .*C = [0-9.]+ .*not below the bound 2/15"
         ${_drumsim} steady --width 4mm)
add_test(NAME drumsim_steady_bound_flux COMMAND ${_expect} fail "W = 0[.]017 m: .*[(]Q = 0[.]02 m2/s[)]: C = 0[.]13.*reaches the bound 2/15"
         ${_drumsim} steady --width 17mm --flux 20000mm2/s)
add_test(NAME drumsim_steady_bad_unit COMMAND ${_expect} fail "--set W: '3deg' has the unit 'deg', expected m, mm"
         ${_drumsim} steady --set W=3deg)
add_test(NAME drumsim_steady_bad_param COMMAND ${_expect} fail "theta1 = .* is outside its valid range"
         ${_drumsim} steady --set theta1=-5deg)
add_test(NAME drumsim_steady_bad_range COMMAND ${_expect} fail "--flux '1:2': expected A:B:N"
         ${_drumsim} steady --flux 1:2)
add_test(NAME drumsim_steady_bad_angle COMMAND ${_expect} fail "--angle 'lsq': expected mean-slope, least-squares or both"
         ${_drumsim} steady --angle lsq)
add_test(NAME drumsim_steady_negative_width COMMAND ${_expect} fail "W = -0[.]031 m must be positive"
         ${_drumsim} steady --width -31mm)
