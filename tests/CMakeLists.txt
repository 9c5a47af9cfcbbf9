# One test executable per module; `ctest -L core` runs the tests that need no DDS.
find_package(GTest REQUIRED)
include(GoogleTest)

# row_add_test(<name> <source> [LIBS lib...] [LABELS label...]): one gtest executable, each of its tests a ctest test.
function(row_add_test name source)
  cmake_parse_arguments(ARG "" "" "LIBS;LABELS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE row::core ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  row_set_warnings(${name})
  if(NOT ARG_LABELS)
    set(ARG_LABELS core)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 120)
endfunction()

add_subdirectory(core)
add_subdirectory(protocol)
add_subdirectory(sim)
add_subdirectory(transport)
add_subdirectory(cli)
add_subdirectory(fleet)
add_subdirectory(scenario)
add_subdirectory(trace)
