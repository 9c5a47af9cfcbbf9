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
