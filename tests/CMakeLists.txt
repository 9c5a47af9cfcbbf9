# One test executable per module; `ctest -L core` runs the tests that need no DDS.
find_package(GTest REQUIRED)
include(GoogleTest)

# row_unit_tests builds every gtest executable of the configuration (scripts/test-fuzz builds it).
add_custom_target(row_unit_tests)

# row_add_test(<name> <source> [LIBS lib...] [LABELS label...]): one gtest executable, each of its tests a ctest test.
function(row_add_test name source)
  cmake_parse_arguments(ARG "" "" "LIBS;LABELS" ${ARGN})
  add_executable(${name} ${source})
  add_dependencies(row_unit_tests ${name})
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
# A ROW_FUZZ build (scripts/test-fuzz: clang, every target with ASan+UBSan) holds the unit tests of the core, the
# protocol, the simulator and the in-process fleet, and the fuzz targets (cmake/fuzz.cmake): nothing that starts a
# `row` process or needs a DDS vendor, so every test of that build runs under the sanitizers.
if(ROW_FUZZ)
  add_subdirectory(fleet)
  return()
endif()
add_subdirectory(transport)
add_subdirectory(cli)
add_subdirectory(docker)
add_subdirectory(fleet)
add_subdirectory(scenario)
add_subdirectory(trace)
add_subdirectory(security)
add_subdirectory(experiment)
add_subdirectory(model)
add_subdirectory(scenarios)
add_subdirectory(multihost)
add_subdirectory(conform)
add_subdirectory(bench)
