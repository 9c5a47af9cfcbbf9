row_add_test(test_scenario test_scenario.cpp LIBS row::scenario)
# Every shipped scenario passes `row scenario check`.
file(GLOB _scenarios ${PROJECT_SOURCE_DIR}/scenarios/*.textproto)
foreach(s IN LISTS _scenarios)
  get_filename_component(_name ${s} NAME_WLE)
  add_test(NAME scenario.check.${_name} COMMAND row scenario check ${s})
  set_tests_properties(scenario.check.${_name} PROPERTIES LABELS core)
endforeach()
# Bad files: the errors carry file and line, and the exit code is 1.
add_test(NAME scenario.check_reports_syntax_line COMMAND row scenario check ${CMAKE_CURRENT_SOURCE_DIR}/bad.textproto)
set_tests_properties(scenario.check_reports_syntax_line PROPERTIES LABELS core
  PASS_REGULAR_EXPRESSION "bad\\.textproto:4:41: Expected double")
add_test(NAME scenario.check_reports_value_lines
         COMMAND row scenario check ${CMAKE_CURRENT_SOURCE_DIR}/bad_values.textproto)
set_tests_properties(scenario.check_reports_value_lines PROPERTIES LABELS core
  PASS_REGULAR_EXPRESSION "bad_values\\.textproto:4: lane 5 is not 0\\.\\.3.*bad_values\\.textproto:5: vehicle id 'ego' is used twice")
foreach(f bad bad_values)
  add_test(NAME scenario.check_fails_on_${f} COMMAND row scenario check ${CMAKE_CURRENT_SOURCE_DIR}/${f}.textproto)
  set_tests_properties(scenario.check_fails_on_${f} PROPERTIES LABELS core WILL_FAIL TRUE)
endforeach()
# The crafted inputs of the fuzz corpus (issue 19) are refused with their reason.
set(_crafted ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/scenario)
add_test(NAME scenario.check_refuses_crafted COMMAND row scenario check ${_crafted}/regress-overlap-at-start.textproto
  ${_crafted}/regress-enum-number.textproto ${_crafted}/regress-bad-utf8-name.textproto ${_crafted}/regress-long-name.textproto)
set_tests_properties(scenario.check_refuses_crafted PROPERTIES LABELS core
  PASS_REGULAR_EXPRESSION "'ego' and 'l1' overlap in lane 1.*strategy 7 is not one of NEW, RSS.*name is not valid UTF-8.*name is 300 bytes long")
# What is not a regular file, or is too large, is refused before it is parsed, in one line (docs/trace.md, "Input
# files"): `row scenario check` exits 1, `row fleet` 2, within a bound (a FIFO would block an open, a device never
# ends).
set(_check_bad ${PROJECT_SOURCE_DIR}/tests/trace/check_bad_file.cmake)
foreach(_case fifo directory)
  add_test(NAME scenario.check_refuses_${_case} COMMAND ${CMAKE_COMMAND} -DROW=$<TARGET_FILE:row> -DCASE=${_case}
    -DDIR=${CMAKE_CURRENT_BINARY_DIR} "-DARGS=scenario|check|@FILE@" -DCODE=1
    "-DREASON=cannot read the scenario: a (FIFO|directory), not a regular file" -P ${_check_bad})
  set_tests_properties(scenario.check_refuses_${_case} PROPERTIES LABELS core TIMEOUT 60)
  add_test(NAME scenario.fleet_refuses_${_case} COMMAND ${CMAKE_COMMAND} -DROW=$<TARGET_FILE:row> -DCASE=${_case}
    -DDIR=${CMAKE_CURRENT_BINARY_DIR} "-DARGS=fleet|--vendor|inproc|@FILE@" -DCODE=2
    "-DREASON=cannot read the scenario: a (FIFO|directory), not a regular file" -P ${_check_bad})
  set_tests_properties(scenario.fleet_refuses_${_case} PROPERTIES LABELS core TIMEOUT 60)
endforeach()
foreach(_dev zero urandom)
  add_test(NAME scenario.check_refuses_dev_${_dev} COMMAND ${CMAKE_COMMAND} -DROW=$<TARGET_FILE:row> -DCASE=path
    -DBAD=/dev/${_dev} -DDIR=${CMAKE_CURRENT_BINARY_DIR} "-DARGS=scenario|check|@FILE@" -DCODE=1
    "-DREASON=/dev/${_dev}: cannot read the scenario: a character device, not a regular file" -P ${_check_bad})
  set_tests_properties(scenario.check_refuses_dev_${_dev} PROPERTIES LABELS core TIMEOUT 60)
  add_test(NAME scenario.fleet_refuses_dev_${_dev} COMMAND ${CMAKE_COMMAND} -DROW=$<TARGET_FILE:row> -DCASE=path
    -DBAD=/dev/${_dev} -DDIR=${CMAKE_CURRENT_BINARY_DIR} "-DARGS=fleet|--vendor|inproc|@FILE@" -DCODE=2
    "-DREASON=/dev/${_dev}: cannot read the scenario: a character device, not a regular file" -P ${_check_bad})
  set_tests_properties(scenario.fleet_refuses_dev_${_dev} PROPERTIES LABELS core TIMEOUT 60)
endforeach()
# A scenario over the limit (4 MiB, row::io::max_scenario_bytes): a sparse file of 5 MiB, made and removed here.
add_test(NAME scenario.check_refuses_too_large COMMAND ${CMAKE_COMMAND} -DROW=$<TARGET_FILE:row> -DCASE=large
  -DDIR=${CMAKE_CURRENT_BINARY_DIR} "-DARGS=scenario|check|@FILE@" -DCODE=1
  "-DREASON=cannot read the scenario: 5242880 bytes, more than the limit of 4194304 bytes" -P ${_check_bad})
set_tests_properties(scenario.check_refuses_too_large PROPERTIES LABELS core TIMEOUT 60)

row_default_timeout(120)
