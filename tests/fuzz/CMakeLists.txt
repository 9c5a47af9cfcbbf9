# Fuzz targets, one per place where outside bytes become the project's values (docs/fuzzing.md):
#   validation   an incoming sample, field by field, through the seam's validation (row::validate)
#   scenario     a scenario file's text through row::scenario::parse
#   trace        a trace file's bytes through row::trace::parse_trace, then summary, blame and plot
# Each has a seed corpus of real files in corpus/<target>/ (crash regressions included, named regress-*).
#
# Every build (any compiler): replay_<target> runs the corpus once (ctest fuzz.<target>.replay, label core).
# ROW_FUZZ=ON (clang): fuzz_<target> is the libFuzzer binary; ctest fuzz.<target>.short runs it for 20000 inputs
# (at most 20 s) from the corpus, writing new inputs to the build tree only (label fuzz).
set(_row_fuzz_targets validation scenario trace)
set(_row_fuzz_libs_validation row::transport row::trace)
set(_row_fuzz_libs_scenario row::scenario)
set(_row_fuzz_libs_trace row::trace)
# The largest input each target is fed (bytes): a real scenario is ~1 kB, the seed traces 2-24 kB.
set(_row_fuzz_max_len_validation 128)
set(_row_fuzz_max_len_scenario 4096)
set(_row_fuzz_max_len_trace 32768)
# Dictionaries (the words of a format) for the targets that have one.
set(_row_fuzz_args_scenario -dict=${CMAKE_CURRENT_SOURCE_DIR}/scenario.dict)

foreach(t IN LISTS _row_fuzz_targets)
  set(_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})

  add_executable(replay_${t} fuzz_${t}.cpp replay_main.cpp)
  target_link_libraries(replay_${t} PRIVATE row::core ${_row_fuzz_libs_${t}})
  row_set_warnings(replay_${t})
  add_test(NAME fuzz.${t}.replay COMMAND replay_${t} ${_corpus})
  set_tests_properties(fuzz.${t}.replay PROPERTIES LABELS core TIMEOUT 120)

  if(ROW_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE row::core ${_row_fuzz_libs_${t}})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    row_set_warnings(fuzz_${t})
    set(_work ${CMAKE_CURRENT_BINARY_DIR}/work/${t})
    file(MAKE_DIRECTORY ${_work}/corpus ${_work}/artifacts)
    # New inputs go to the first directory (the build tree's), the committed corpus is read only.
    add_test(NAME fuzz.${t}.short
             COMMAND fuzz_${t} -runs=20000 -max_total_time=20 -max_len=${_row_fuzz_max_len_${t}} -timeout=10
                     -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=${_work}/artifacts/
                     ${_row_fuzz_args_${t}} ${_work}/corpus ${_corpus})
    set_tests_properties(fuzz.${t}.short PROPERTIES LABELS fuzz TIMEOUT 120)
  endif()
endforeach()

# The tool that made corpus/validation/ from a recorded trace (see its header).
add_executable(make_validation_corpus make_validation_corpus.cpp)
target_link_libraries(make_validation_corpus PRIVATE row::core row::trace)
row_set_warnings(make_validation_corpus)

if(ROW_FUZZ)
  add_custom_target(row_fuzz DEPENDS fuzz_validation fuzz_scenario fuzz_trace)
endif()
