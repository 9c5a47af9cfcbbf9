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
  # One label: gtest_discover_tests writes the properties unquoted into its generated file, where a list would split
  # into name-value pairs ("LABELS transport fastdds TIMEOUT 120" loses the second label and the TIMEOUT).
  list(LENGTH ARG_LABELS _count)
  if(NOT _count EQUAL 1)
    message(FATAL_ERROR "row_add_test(${name}): one label, not '${ARG_LABELS}' (gtest_discover_tests splits a list)")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES LABELS ${ARG_LABELS} TIMEOUT 120)
endfunction()

# Gives every test of the calling directory that has no TIMEOUT one of `seconds` (docs/testing.md: every wait is
# bounded; ctest's own default is no practical bound). Called at the end of a directory's CMakeLists.txt; the check
# `tests.registration` finds a test that still has none.
function(row_default_timeout seconds)
  get_property(_tests DIRECTORY PROPERTY TESTS)
  foreach(_test IN LISTS _tests)
    get_test_property(${_test} TIMEOUT _timeout)
    if(NOT _timeout)
      set_tests_properties(${_test} PROPERTIES TIMEOUT ${seconds})
    endif()
  endforeach()
endfunction()

# The registration rules ctest can show (docs/testing.md): every test has a TIMEOUT and a label, no two tests pass the
# same --domain; and the check refuses a tree that breaks them.
add_test(NAME tests.registration
         COMMAND ${CMAKE_COMMAND} -DCTEST=${CMAKE_CTEST_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/registration/check_registration.cmake)
add_test(NAME tests.registration_refuses_a_bad_tree
         COMMAND ${CMAKE_COMMAND} -DCTEST=${CMAKE_CTEST_COMMAND}
                 -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/registration/check_registration.cmake
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/registration_bad_tree
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/registration/refuses_bad_registration.cmake)
set_tests_properties(tests.registration tests.registration_refuses_a_bad_tree PROPERTIES LABELS core TIMEOUT 300)

# The include rule of the layers (scripts/check-layers): no include crosses a layer the wrong way.
add_test(NAME layers.include_rule COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-layers ${PROJECT_SOURCE_DIR})
set_tests_properties(layers.include_rule PROPERTIES LABELS core TIMEOUT 60)
add_test(NAME layers.include_rule_refuses_an_upward_include
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layers/refuses_upward_include.sh ${PROJECT_SOURCE_DIR}/scripts/check-layers)
set_tests_properties(layers.include_rule_refuses_an_upward_include PROPERTIES LABELS core TIMEOUT 60)
# The tree is formatted as .clang-format says (scripts/check-format), and the check refuses a file that is not.
add_test(NAME format.tree COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format ${PROJECT_SOURCE_DIR})
add_test(NAME format.refuses_an_unformatted_file
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/format/refuses_unformatted.sh ${PROJECT_SOURCE_DIR}/scripts/check-format
                 ${PROJECT_SOURCE_DIR}/.clang-format)
set_tests_properties(format.tree format.refuses_an_unformatted_file PROPERTIES LABELS core TIMEOUT 120)
# The core configures without the packages of the layers above it (Protobuf, CLI11, nlohmann-json, the DDS vendors):
# they are hidden from find_package, and the configure must choose ROW_CORE_ONLY by itself.
if(NOT ROW_CORE_ONLY AND NOT ROW_FUZZ)
  set(_core_only ${PROJECT_BINARY_DIR}/core-only-configure)
  add_test(NAME layers.core_only_configures
           COMMAND sh -c "rm -rf '${_core_only}' && '${CMAKE_COMMAND}' -S '${PROJECT_SOURCE_DIR}' -B '${_core_only}' \
                   -DROW_WITH_CYCLONEDDS=OFF -DROW_WITH_FASTDDS=OFF -DCMAKE_DISABLE_FIND_PACKAGE_Protobuf=ON \
                   -DCMAKE_DISABLE_FIND_PACKAGE_CLI11=ON -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON; \
                   code=$?; rm -rf '${_core_only}'; exit $code")
  set_tests_properties(layers.core_only_configures PROPERTIES LABELS core TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "row: ROW_CORE_ONLY: building"
                       FAIL_REGULAR_EXPRESSION "CMake Error;Configuring incomplete")
endif()

add_subdirectory(io)
add_subdirectory(model)
add_subdirectory(protocol)
add_subdirectory(vehicle)
add_subdirectory(host)
add_subdirectory(sim)
if(ROW_CORE_ONLY)
  return()
endif()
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
add_subdirectory(spin)
add_subdirectory(scenarios)
add_subdirectory(multihost)
add_subdirectory(conform)
add_subdirectory(bench)
add_subdirectory(install)
add_subdirectory(scripts)
