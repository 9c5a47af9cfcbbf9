row_add_test(test_lockstep test_lockstep.cpp LIBS row::fleet)
row_add_test(test_clock_master test_clock_master.cpp LIBS row::fleet)
row_add_test(test_inproc_run test_inproc_run.cpp LIBS row::fleet)
row_add_test(test_step_observer test_step_observer.cpp LIBS row::fleet)
row_add_test(test_lockstep_supervisor test_lockstep_supervisor.cpp LIBS row::fleet)
row_add_test(test_run_judge test_run_judge.cpp LIBS row::fleet)
row_add_test(test_foreign_run test_foreign_run.cpp LIBS row::fleet)

# Fleets of processes over DDS, once per vendor (and mixed), each in a network namespace and domain of its own.
add_executable(test_fleet_processes test_fleet_processes.cpp)
target_link_libraries(test_fleet_processes PRIVATE GTest::gtest)
row_set_warnings(test_fleet_processes)
function(row_add_fleet_test vendor domain)
  add_test(NAME fleet_processes.${vendor}
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/netns-run $<TARGET_FILE:test_fleet_processes>
                   --row=$<TARGET_FILE:row> --vendor=${vendor} --domain=${domain}
                   --scenarios=${PROJECT_SOURCE_DIR}/scenarios ${ARGN})
  set_tests_properties(fleet_processes.${vendor} PROPERTIES LABELS "transport;fleet;${vendor}" TIMEOUT 400
                       RESOURCE_LOCK dds)
endfunction()
if(ROW_WITH_CYCLONEDDS)
  row_add_fleet_test(cyclonedds 71 --gtest_filter=-*OneHundredSteps*:FleetLifecycle.*)
  # Issue 19: fleets killed, vehicles stopped, two fleets on one domain (a domain of their own).
  add_test(NAME fleet_lifecycle.cyclonedds
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/netns-run $<TARGET_FILE:test_fleet_processes>
                   --row=$<TARGET_FILE:row> --vendor=cyclonedds --domain=180
                   --scenarios=${PROJECT_SOURCE_DIR}/scenarios --gtest_filter=FleetLifecycle.*)
  set_tests_properties(fleet_lifecycle.cyclonedds PROPERTIES LABELS "transport;fleet;cyclonedds" TIMEOUT 400
                       RESOURCE_LOCK dds)
endif()
if(ROW_WITH_FASTDDS)
  row_add_fleet_test(fastdds 72 --gtest_filter=*OneHundredSteps*)
endif()
if(ROW_WITH_CYCLONEDDS AND ROW_WITH_FASTDDS)
  row_add_fleet_test(mixed 73 --gtest_filter=*OneHundredSteps*)
endif()
if(ROW_WITH_CYCLONEDDS)
  add_test(NAME fleet_no_spawn.cyclonedds
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/netns-run ${CMAKE_CURRENT_SOURCE_DIR}/no_spawn.sh $<TARGET_FILE:row>
                   ${PROJECT_SOURCE_DIR}/docker/scenario.textproto 74)
  set_tests_properties(fleet_no_spawn.cyclonedds PROPERTIES LABELS "transport;fleet;cyclonedds" TIMEOUT 120
                       RESOURCE_LOCK dds)
endif()
set(_same_vendors "")
if(ROW_WITH_CYCLONEDDS)
  list(APPEND _same_vendors cyclonedds)
endif()
if(ROW_WITH_FASTDDS)
  list(APPEND _same_vendors fastdds)
endif()
if(ROW_WITH_CYCLONEDDS AND ROW_WITH_FASTDDS)
  list(APPEND _same_vendors mixed)
endif()
if(_same_vendors)
  add_test(NAME fleet_same_trace
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/netns-run ${CMAKE_CURRENT_SOURCE_DIR}/same_trace.sh $<TARGET_FILE:row> 75
                   ${_same_vendors})
  set_tests_properties(fleet_same_trace PROPERTIES LABELS "transport;fleet" TIMEOUT 600
                       PASS_REGULAR_EXPRESSION "same trace digest" RESOURCE_LOCK dds)
endif()
