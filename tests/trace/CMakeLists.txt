# row::trace: the trace format (round trip, digest, hostile bytes) and `row trace` on a trace of a real trial.
row_add_test(test_trace test_trace.cpp LIBS row::trace row::sim row::io row_trace_proto)

# A test-only generator: the trace of one in-process merge trial (row::sim::make_merge_world) with the referee's
# events. Seed 3 at 1200 veh/h, consent 0.5: requests, a reject and a completed lane change.
add_executable(make_trace make_trace.cpp)
target_link_libraries(make_trace PRIVATE row::trace row::sim row_trace_proto)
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

# A missing file, garbage and a truncated trace: exit code 2 and the offset on stderr, in one line.
set(_check_bad ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_file.cmake)
foreach(_case missing garbage truncated)
  add_test(NAME trace.cli_bad_${_case} COMMAND ${CMAKE_COMMAND} -DROW=$<TARGET_FILE:row> -DTRACE=${_trace}
    -DCASE=${_case} -DDIR=${CMAKE_CURRENT_BINARY_DIR} -P ${_check_bad})
  set_tests_properties(trace.cli_bad_${_case} PROPERTIES LABELS core FIXTURES_REQUIRED trace_file)
endforeach()

# What is not a regular file is refused before it is read (docs/trace.md, "Input files"): a FIFO never blocks the
# open, a device is never read.
foreach(_case fifo directory)
  add_test(NAME trace.cli_refuses_${_case} COMMAND ${CMAKE_COMMAND} -DROW=$<TARGET_FILE:row> -DCASE=${_case}
    -DDIR=${CMAKE_CURRENT_BINARY_DIR} "-DREASON=byte 0: cannot open: a (FIFO|directory), not a regular file" -P ${_check_bad})
  set_tests_properties(trace.cli_refuses_${_case} PROPERTIES LABELS core TIMEOUT 60)
endforeach()
foreach(_dev zero urandom)
  foreach(_cmd summary blame plot)
    add_test(NAME trace.cli_refuses_dev_${_dev}_${_cmd} COMMAND ${CMAKE_COMMAND} -DROW=$<TARGET_FILE:row> -DCASE=path
      -DBAD=/dev/${_dev} -DDIR=${CMAKE_CURRENT_BINARY_DIR} "-DARGS=trace|${_cmd}|@FILE@"
      "-DREASON=/dev/${_dev}: byte 0: cannot open: a character device, not a regular file" -P ${_check_bad})
    set_tests_properties(trace.cli_refuses_dev_${_dev}_${_cmd} PROPERTIES LABELS core TIMEOUT 60)
  endforeach()
endforeach()

# The crafted traces (make_trace --hostile: each one change away from the trial's trace; copies in
# tests/fuzz/corpus/trace): refused with the record at fault and why.
set(_hostile_dir ${CMAKE_CURRENT_BINARY_DIR}/hostile)
add_test(NAME trace.make_hostile COMMAND make_trace --hostile ${_trace} ${_hostile_dir})
set_tests_properties(trace.make_hostile PROPERTIES LABELS core FIXTURES_REQUIRED trace_file
  FIXTURES_SETUP hostile_traces)
set(_reason_cut-at-record-boundary "trace ends after step [0-9]+ without its end record \\(footer\\): incomplete")
set(_reason_unknown-vehicle "record [0-9]+: entry: vehicle_state id 'ghost' is not a vehicle of the header")
set(_reason_speed-minus-1e300 "record [0-9]+: entry: vehicle_state speed_mps -1e\\+300 is outside 0 \\.\\. 60")
set(_reason_steps-backwards "record [0-9]+: entry: step -1 after step [0-9]+: steps never go back")
set(_reason_event-unknown-vehicle "record [0-9]+: footer: event [0-9]+: event other 'ghost' is not a vehicle of the header")
foreach(_name cut-at-record-boundary unknown-vehicle speed-minus-1e300 steps-backwards event-unknown-vehicle)
  foreach(_cmd summary blame)
    add_test(NAME trace.cli_refuses_${_name}_${_cmd} COMMAND ${CMAKE_COMMAND} -DROW=$<TARGET_FILE:row> -DCASE=path
      -DBAD=${_hostile_dir}/hostile-${_name}.trace -DDIR=${CMAKE_CURRENT_BINARY_DIR} "-DARGS=trace|${_cmd}|@FILE@"
      "-DREASON=byte [0-9]+: ${_reason_${_name}}" -P ${_check_bad})
    set_tests_properties(trace.cli_refuses_${_name}_${_cmd} PROPERTIES LABELS core FIXTURES_REQUIRED hostile_traces)
  endforeach()
endforeach()

# gnuplot's error output (several lines) as one line, exit 1.
add_test(NAME trace.cli_plot_error_is_one_line COMMAND ${CMAKE_COMMAND} -DROW=$<TARGET_FILE:row> -DTRACE=${_trace}
  -DDIR=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_plot_error.cmake)
set_tests_properties(trace.cli_plot_error_is_one_line PROPERTIES LABELS core FIXTURES_REQUIRED trace_file)

row_default_timeout(120)
