# row::trace: the trace format (round trip, digest, hostile bytes) and `row trace` on a trace of a real trial.
row_add_test(test_trace test_trace.cpp LIBS row::trace row::sim row_trace_proto)

# A test-only generator: the trace of one in-process merge trial (row::sim::make_merge_world) with the referee's
# events. Seed 3 at 1200 veh/h, consent 0.5: requests, a reject and a completed lane change.
add_executable(make_trace make_trace.cpp)
target_link_libraries(make_trace PRIVATE row::trace row::sim)
row_set_warnings(make_trace)

set(_trace ${CMAKE_CURRENT_BINARY_DIR}/trial.trace)
add_test(NAME trace.make COMMAND make_trace ${_trace} 3 1200 0.5 120)
set_tests_properties(trace.make PROPERTIES LABELS core FIXTURES_SETUP trace_file)

string(REPEAT "[0-9a-f]" 16 _hex16)  # CMake regexes have no {n}
string(CONCAT _summary
  "vehicles: [0-9]+ \\(1 merging.*row_merge_request +[1-9]"
  ".*merging vehicle ego: completed, time cost [0-9]+\\.[0-9]+ s"
  ".*requests sent [1-9][0-9]*, consents [0-9]+, rejects [0-9]+, timed out [0-9]+"
  ".*digest: ${_hex16}\n")
add_test(NAME trace.cli_summary COMMAND row trace summary ${_trace})
set_tests_properties(trace.cli_summary PROPERTIES LABELS core FIXTURES_REQUIRED trace_file
  PASS_REGULAR_EXPRESSION "${_summary}")

add_test(NAME trace.cli_blame COMMAND row trace blame ${_trace})
set_tests_properties(trace.cli_blame PROPERTIES LABELS core FIXTURES_REQUIRED trace_file
  PASS_REGULAR_EXPRESSION "no collision")

set(_png ${CMAKE_CURRENT_BINARY_DIR}/trial.png)
add_test(NAME trace.cli_plot COMMAND ${CMAKE_COMMAND} -DROW=$<TARGET_FILE:row> -DTRACE=${_trace} -DPNG=${_png}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/check_plot.cmake)
set_tests_properties(trace.cli_plot PROPERTIES LABELS core FIXTURES_REQUIRED trace_file)

# A missing file, garbage and a truncated trace: exit code 2 and the offset on stderr.
foreach(_case missing garbage truncated)
  add_test(NAME trace.cli_bad_${_case} COMMAND ${CMAKE_COMMAND} -DROW=$<TARGET_FILE:row> -DTRACE=${_trace}
    -DCASE=${_case} -DDIR=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_file.cmake)
  set_tests_properties(trace.cli_bad_${_case} PROPERTIES LABELS core FIXTURES_REQUIRED trace_file)
endforeach()
