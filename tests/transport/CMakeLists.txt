# The queue between the vendor threads and the vehicle, and its wake filter: no DDS, no process.
row_add_test(test_incoming_queue test_incoming_queue.cpp LIBS row::transport LABELS transport)
# The checks of a configuration every DDS adapter makes (config_checks.hpp): no DDS.
row_add_test(test_config_checks test_config_checks.cpp LIBS row::transport_base LABELS transport)
if(ROW_WITH_FASTDDS)
  # The thread id cache an executable opts into (row::fastdds_tid_cache, tid_cache.cpp): a unit test, no participant
  # is created. Label fastdds (the Fast DDS adapter's piece; row_add_test takes one label).
  row_add_test(test_fastdds_thread_id test_fastdds_thread_id.cpp LIBS row::fastdds_tid_cache ${CMAKE_DL_LIBS}
               LABELS fastdds)
endif()

# The conformance suite: one executable, registered once per backend. DDS runs go through scripts/netns-run (a
# network namespace of their own when root) and each gets a domain id of its own.
add_executable(transport_probe transport_probe.cpp)
target_link_libraries(transport_probe PRIVATE row::transport)
row_set_warnings(transport_probe)
add_executable(test_transport_conformance test_transport_conformance.cpp)
target_link_libraries(test_transport_conformance PRIVATE row::transport GTest::gtest)
row_set_warnings(test_transport_conformance)

set(_netns ${PROJECT_SOURCE_DIR}/scripts/netns-run)
function(row_add_conformance name vendor domain)
  add_test(NAME transport_conformance.${name}
           COMMAND ${_netns} $<TARGET_FILE:test_transport_conformance> --vendor=${vendor} --domain=${domain}
                   --probe=$<TARGET_FILE:transport_probe> ${ARGN})
  set_tests_properties(transport_conformance.${name} PROPERTIES LABELS "transport;${vendor}" TIMEOUT 240
                       RESOURCE_LOCK dds)
endfunction()
row_add_conformance(inproc inproc 61)
if(ROW_WITH_CYCLONEDDS)
  row_add_conformance(cyclonedds cyclonedds 62)
endif()
if(ROW_WITH_FASTDDS)
  row_add_conformance(fastdds fastdds 63)
endif()
if(ROW_WITH_CYCLONEDDS AND ROW_WITH_FASTDDS)
  row_add_conformance(cyclonedds_with_fastdds_peer cyclonedds 64 --peer-vendor=fastdds
                      --gtest_filter=*Negotiation*:*Killed*)
  row_add_conformance(fastdds_with_cyclonedds_peer fastdds 65 --peer-vendor=cyclonedds
                      --gtest_filter=*Negotiation*:*Killed*)
endif()

# Real packet loss: two network namespaces of the test's own joined by a veth pair, nftables dropping 0 / 20 / 50 %
# of the UDP packets into one of them; a transport_probe negotiation across them must still complete
# (docs/faults-network.md). Needs root (skipped otherwise); makes its own namespaces, so no scripts/netns-run.
if(ROW_WITH_CYCLONEDDS)
  add_test(NAME transport_packet_loss.cyclonedds
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packet_loss.sh $<TARGET_FILE:transport_probe> 140 0 20 50)
  set_tests_properties(transport_packet_loss.cyclonedds PROPERTIES LABELS "transport;cyclonedds" TIMEOUT 300
                       RESOURCE_LOCK dds SKIP_RETURN_CODE 77)
endif()

# The --network spec (network_config.hpp): parsing and the generated XML as ctest tests of their own; the Exchange
# cases (two participants find each other over the generated XML on loopback) one by one through scripts/netns-run,
# each with a domain id of its own.
add_executable(test_network_config test_network_config.cpp)
target_link_libraries(test_network_config PRIVATE row::transport GTest::gtest)
row_set_warnings(test_network_config)
gtest_discover_tests(test_network_config TEST_FILTER "-OnLoopback/*" DISCOVERY_TIMEOUT 30
                     PROPERTIES LABELS transport TIMEOUT 60)
function(row_add_network_exchange case vendor domain)
  add_test(NAME transport_network_config.${case}
           COMMAND ${_netns} $<TARGET_FILE:test_network_config> --domain=${domain}
                   --gtest_filter=OnLoopback/Exchange.TwoParticipantsCarryAState/${case})
  set_tests_properties(transport_network_config.${case} PROPERTIES LABELS "transport;multihost;${vendor}"
                       TIMEOUT 60 RESOURCE_LOCK dds PASS_REGULAR_EXPRESSION "PASSED  \\] 1 test\\.")
endfunction()
if(ROW_WITH_CYCLONEDDS)
  row_add_network_exchange(cyclonedds_interface cyclonedds 191)
  row_add_network_exchange(cyclonedds_peers cyclonedds 192)
endif()
if(ROW_WITH_FASTDDS)
  row_add_network_exchange(fastdds_interface fastdds 193)
  row_add_network_exchange(fastdds_peers fastdds 194)
endif()

# Road-segment partitions of vehicle_state (row/transport/segments.hpp): the arithmetic, the names, the sender check and
# the aggregation of peer events as unit tests; the OnDds case (three vehicle processes on 200 m segments: adjacent
# hear each other, two apart do not, a move brings them together silently, a move away loses them, a killed one is
# lost) once per vendor through
# scripts/netns-run, each with a domain id of its own.
add_executable(test_segments test_segments.cpp)
target_link_libraries(test_segments PRIVATE row::transport GTest::gtest)
row_set_warnings(test_segments)
gtest_discover_tests(test_segments TEST_FILTER "-OnDds.*" DISCOVERY_TIMEOUT 30 PROPERTIES LABELS transport TIMEOUT 60)
function(row_add_segments_dds vendor domain)
  add_test(NAME transport_segments.${vendor}
           COMMAND ${_netns} $<TARGET_FILE:test_segments> --vendor=${vendor} --domain=${domain} --gtest_filter=OnDds.*
                   ${ARGN})
  set_tests_properties(transport_segments.${vendor} PROPERTIES LABELS "transport;${vendor}" TIMEOUT 90
                       RESOURCE_LOCK dds PASS_REGULAR_EXPRESSION "PASSED  \\] 1 test\\.")
endfunction()
if(ROW_WITH_CYCLONEDDS)
  row_add_segments_dds(cyclonedds 201)
endif()
if(ROW_WITH_FASTDDS)
  row_add_segments_dds(fastdds 202)
endif()

# The QoS table (qos_of, reader_qos_of: best-effort state readers for real-time vehicles) and its Cyclone and Fast DDS
# QoS objects as unit tests; the OnDds case (a reliable writer, a best-effort and a reliable state reader in one
# process) once per vendor through scripts/netns-run, each with a domain id of its own.
add_executable(test_qos test_qos.cpp)
target_link_libraries(test_qos PRIVATE row::transport GTest::gtest)
if(ROW_WITH_CYCLONEDDS)
  find_package(CycloneDDS REQUIRED)
  target_compile_definitions(test_qos PRIVATE ROW_TEST_CYCLONEDDS)
  target_include_directories(test_qos PRIVATE ${PROJECT_SOURCE_DIR}/src/transport)
  target_link_libraries(test_qos PRIVATE row::transport_cyclonedds CycloneDDS::ddsc)
endif()
if(ROW_WITH_FASTDDS)
  target_compile_definitions(test_qos PRIVATE ROW_TEST_FASTDDS)
  target_include_directories(test_qos PRIVATE ${PROJECT_SOURCE_DIR}/src/transport/fastdds)
  target_link_libraries(test_qos PRIVATE row::transport_fastdds fastrtps)
endif()
row_set_warnings(test_qos)
gtest_discover_tests(test_qos TEST_FILTER "-OnDds.*" DISCOVERY_TIMEOUT 30 PROPERTIES LABELS transport TIMEOUT 60)
function(row_add_qos_dds vendor domain)
  add_test(NAME transport_qos.${vendor}
           COMMAND ${_netns} $<TARGET_FILE:test_qos> --vendor=${vendor} --domain=${domain} --gtest_filter=OnDds.*)
  set_tests_properties(transport_qos.${vendor} PROPERTIES LABELS "transport;${vendor}" TIMEOUT 60
                       RESOURCE_LOCK dds PASS_REGULAR_EXPRESSION "PASSED  \\] 1 test\\.")
endfunction()
if(ROW_WITH_CYCLONEDDS)
  row_add_qos_dds(cyclonedds 204)
endif()
if(ROW_WITH_FASTDDS)
  row_add_qos_dds(fastdds 205)
endif()
