# The scenarios with expectations (scenarios/fig11-*, fail-*, fault-*): each one in-process (label core) and as a
# lockstep fleet over Cyclone DDS (label dds), with the same trace digest. DDS domains 30 + n, one per scenario
# (30-59 are kept for them: no other test uses a domain below 61).
file(GLOB _scenarios RELATIVE ${PROJECT_SOURCE_DIR}/scenarios CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/scenarios/fig11-*.textproto
  ${PROJECT_SOURCE_DIR}/scenarios/fail-*.textproto
  ${PROJECT_SOURCE_DIR}/scenarios/fault-*.textproto)
list(SORT _scenarios)
set(_script ${CMAKE_CURRENT_SOURCE_DIR}/run_scenario.sh)
set(_domain 30)
foreach(_file ${_scenarios})
  string(REPLACE ".textproto" "" _name ${_file})
  add_test(NAME scenario.${_name}.inproc COMMAND ${_script} $<TARGET_FILE:row> ${PROJECT_SOURCE_DIR}/scenarios/${_file})
  set_tests_properties(scenario.${_name}.inproc PROPERTIES LABELS "core;scenario" TIMEOUT 120)
  if(ROW_WITH_CYCLONEDDS)
    add_test(NAME scenario.${_name}.cyclonedds
             COMMAND ${PROJECT_SOURCE_DIR}/scripts/netns-run ${_script} $<TARGET_FILE:row>
                     ${PROJECT_SOURCE_DIR}/scenarios/${_file} cyclonedds ${_domain})
    set_tests_properties(scenario.${_name}.cyclonedds PROPERTIES LABELS "dds;scenario;cyclonedds" TIMEOUT 360
                         RESOURCE_LOCK dds)
  endif()
  math(EXPR _domain "${_domain} + 1")
endforeach()
if(_domain GREATER 60)
  message(FATAL_ERROR "tests/scenarios: more scenarios than domains 30-59; give them a larger range")
endif()
