# refuses_bad_registration.cmake: check_registration.cmake must refuse a build tree with a test without a TIMEOUT,
# a test without a label and two tests on one --domain, naming each.
#   cmake -DCTEST=... -DCHECK=.../check_registration.cmake -DWORK=DIR -P refuses_bad_registration.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(WRITE "${WORK}/CTestTestfile.cmake" [=[
add_test(no_timeout "/bin/true" "--domain=5")
set_tests_properties(no_timeout PROPERTIES LABELS core)
add_test(no_label "/bin/true")
set_tests_properties(no_label PROPERTIES TIMEOUT 5)
add_test(same_domain "/bin/true" "--domain" "5")
set_tests_properties(same_domain PROPERTIES LABELS core TIMEOUT 5)
]=])
execute_process(COMMAND "${CMAKE_COMMAND}" -DCTEST=${CTEST} -DBUILD=${WORK} -P "${CHECK}" RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE out)
file(REMOVE_RECURSE "${WORK}")
if(rc EQUAL 0)
  message(FATAL_ERROR "the check passed a tree it must refuse:\n${out}")
endif()
foreach(expected "no_timeout: no TIMEOUT" "no_label: no label" "same_domain: domain 5 is also no_timeout's"
                 "3 registration problem")
  string(FIND "${out}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the check's output lacks '${expected}':\n${out}")
  endif()
endforeach()
message("refused, naming all three")
