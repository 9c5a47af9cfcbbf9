# Fleets across hosts (docs/deployment.md): the split of a scenario over a hosts file, and a lockstep scenario run
# in-process for a reference digest, then split over three network namespaces joined by a bridge, whole and with one
# host cut off mid-run. Every test here carries the label multihost.
set_property(DIRECTORY PROPERTY LABELS multihost)
add_executable(test_hosts_file test_hosts_file.cpp)
target_link_libraries(test_hosts_file PRIVATE row_hosts GTest::gtest GTest::gtest_main)
row_set_warnings(test_hosts_file)
gtest_discover_tests(test_hosts_file DISCOVERY_TIMEOUT 30 PROPERTIES LABELS fleet TIMEOUT 60)

# Needs root and `ip` (skipped otherwise: exit 77); makes and removes its own namespaces, so no scripts/netns-run.
# Each run is 30 simulated s (ROW_MH_UNTIL), each part under a 120 s `timeout` (ROW_MH_PART_BOUND), the whole test
# under ctest's 300 s. The split run must give the in-process digest; the cut run must lose exactly host 2's
# vehicles, go on to its end, and see no collision and no right-of-way violation (split_fleet.sh).
# Host 2, the one cut off, runs t4 (the vehicle the ego asks, and merges in front of, in the in-process run) and
# every vehicle behind it in lane 2: the cut leaves lost vehicles right beside the merging one, and no live vehicle
# following a lost one (a driving vehicle brakes for a lost leader where it was last heard; its followers' marginal
# Eq 1-1 violations would be no part of this test).
set(_row_mh_host2 t4,t5,t6,t7,t8,t9,t10,t11,t12,t13,t14,t15,t16,t17,t18)
if(ROW_WITH_CYCLONEDDS)
  add_test(NAME multihost_split_fleet.cyclonedds
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/split_fleet.sh $<TARGET_FILE:row>
                   ${PROJECT_SOURCE_DIR}/scenarios/fig2-default.textproto 195 cyclonedds-multicast ${_row_mh_host2})
  set_tests_properties(multihost_split_fleet.cyclonedds PROPERTIES LABELS "fleet;multihost;cyclonedds" TIMEOUT 300
                       RESOURCE_LOCK dds SKIP_RETURN_CODE 77)
endif()
# Not in ctest: the same on Fast DDS with its discovery server (`split_fleet.sh ROW SCENARIO DOMAIN
# fastdds-discovery-server HOST2`, with ROW_MH_UNTIL=10) runs the same checks, but its cut run is not reliable: a
# cut can fall between a host's step report reaching part 0 and its samples reaching every vehicle, and a vehicle
# then waits for those samples until it is dropped as lost itself (docs/deployment.md, "The test").
