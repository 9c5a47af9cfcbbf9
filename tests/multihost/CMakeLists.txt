# Fleets across hosts (docs/deployment.md): the split of a scenario over a hosts file, and one lockstep run split
# over three network namespaces joined by a bridge. Every test here carries the label multihost.
set_property(DIRECTORY PROPERTY LABELS multihost)
add_executable(test_hosts_file test_hosts_file.cpp)
target_link_libraries(test_hosts_file PRIVATE row_hosts GTest::gtest GTest::gtest_main)
row_set_warnings(test_hosts_file)
gtest_discover_tests(test_hosts_file DISCOVERY_TIMEOUT 30 PROPERTIES LABELS fleet TIMEOUT 60)

# Needs root and `ip` (skipped otherwise: exit 77); makes and removes its own namespaces, so no scripts/netns-run.
if(ROW_WITH_CYCLONEDDS)
  add_test(NAME multihost_split_fleet.cyclonedds
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/split_fleet.sh $<TARGET_FILE:row>
                   ${PROJECT_SOURCE_DIR}/scenarios/fig2-default.textproto 195)
  set_tests_properties(multihost_split_fleet.cyclonedds PROPERTIES LABELS "fleet;multihost;cyclonedds" TIMEOUT 300
                       RESOURCE_LOCK dds SKIP_RETURN_CODE 77)
endif()
