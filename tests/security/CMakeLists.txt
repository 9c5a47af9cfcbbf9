# DDS Security (docs/security.md): one gtest executable that makes its own key material with `row security init`
# and drives security_probe processes, registered once per vendor. Domain ids 120-129; through scripts/netns-run
# (a network namespace of its own when root, where the capture test sniffs `lo`); serialised with the other DDS tests.
# row::security, the documents and the openssl commands, with a recording runner instead of openssl (label core).
row_add_test(test_key_material test_key_material.cpp LIBS row::security)
add_executable(security_probe security_probe.cpp)
target_link_libraries(security_probe PRIVATE row::transport)
row_set_warnings(security_probe)
add_executable(test_security test_security.cpp)
target_link_libraries(test_security PRIVATE row::transport GTest::gtest)
row_set_warnings(test_security)

function(row_add_security name vendor domain)
  add_test(NAME security.${name}
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/netns-run $<TARGET_FILE:test_security> --vendor=${vendor}
                   --domain=${domain} --probe=$<TARGET_FILE:security_probe> --row=$<TARGET_FILE:row> ${ARGN})
  set_tests_properties(security.${name} PROPERTIES LABELS "security;${vendor}" TIMEOUT 300 RESOURCE_LOCK dds)
endfunction()
if(ROW_WITH_CYCLONEDDS)
  row_add_security(cyclonedds cyclonedds 121)
endif()
if(ROW_WITH_FASTDDS)
  row_add_security(fastdds fastdds 122)
endif()

# A hostile participant on a fleet's domain (issue 19, docs/fleet.md "What a run without --secure trusts"): the
# fleet's summary takes none of its claims without --secure, and with --secure none of them gets in. Domain ids
# 185-186.
add_executable(hostile_probe hostile_probe.cpp)
target_link_libraries(hostile_probe PRIVATE row::transport)
row_set_warnings(hostile_probe)
add_executable(test_hostile test_hostile.cpp)
target_link_libraries(test_hostile PRIVATE GTest::gtest)
row_set_warnings(test_hostile)
function(row_add_hostile vendor domain)
  add_test(NAME security_hostile.${vendor}
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/netns-run $<TARGET_FILE:test_hostile> --vendor=${vendor}
                   --domain=${domain} --probe=$<TARGET_FILE:hostile_probe> --row=$<TARGET_FILE:row>)
  set_tests_properties(security_hostile.${vendor} PROPERTIES LABELS "security;${vendor}" TIMEOUT 400
                       RESOURCE_LOCK dds)
endfunction()
if(ROW_WITH_CYCLONEDDS)
  row_add_hostile(cyclonedds 185)
endif()
if(ROW_WITH_FASTDDS)
  row_add_hostile(fastdds 186)
endif()
