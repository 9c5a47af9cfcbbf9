# The conformance kit: in-process (every case against this project's vehicle and against fault agents, one manual
# clock), then `row conform` against `row vehicle` processes over DDS, per vendor and across vendors.
row_add_test(test_conform test_conform.cpp LIBS row::conform row::fleet)

# Over DDS: conform_dds.sh runs `row conform` against `row vehicle` processes, each run in a network namespace of its
# own (scripts/netns-run) with a domain id of its own (150-169). The kit starts, bounds and ends every vehicle.
set(_conform ${PROJECT_SOURCE_DIR}/scripts/netns-run ${CMAKE_CURRENT_SOURCE_DIR}/conform_dds.sh)
# row_add_conform_test(<name> <kit vendor> <IUT vendor> <domain> <role> <cases> [<fault> <expected text>])
function(row_add_conform_test name kit iut domain role cases)
  add_test(NAME conform_dds.${name} COMMAND ${_conform} $<TARGET_FILE:row> ${kit} ${iut} ${domain} ${role} ${cases}
           ${ARGN})
  set(_labels "transport;conform;${kit}")
  if(NOT kit STREQUAL iut)
    set(_labels "transport;conform;mixed")
  endif()
  set_tests_properties(conform_dds.${name} PROPERTIES LABELS "${_labels}" TIMEOUT 240 RESOURCE_LOCK dds)
endfunction()
if(ROW_WITH_CYCLONEDDS)
  # The whole catalogue passes against this project's vehicle.
  row_add_conform_test(cyclonedds.responder cyclonedds cyclonedds 150 responder "responder.*")
  row_add_conform_test(cyclonedds.merging cyclonedds cyclonedds 151 merging "merging.*")
  # Broken vehicles fail the matching case, with a message that says what was expected and what came.
  row_add_conform_test(fault.answers_twice cyclonedds cyclonedds 156 responder responder.duplicate_same_answer
                       CONTRADICTORY_ANSWERS "to request 1 the same as the first, consent, got reject")
  row_add_conform_test(fault.answers_for_another cyclonedds cyclonedds 157 responder
                       responder.ignores_other_addressee "IMPERSONATE forge: true"
                       "addressed to f9, got consent claiming to be from f9")
  row_add_conform_test(fault.goes_silent cyclonedds cyclonedds 158 responder responder.keeps_publishing_state
                       FREEZE "VehicleState.stamp_ns")
  row_add_conform_test(fault.merges_early cyclonedds cyclonedds 159 merging merging.waits_for_consent
                       MERGE_BEFORE_ANSWER "expected no lateral move before")
endif()
if(ROW_WITH_FASTDDS)
  row_add_conform_test(fastdds.responder fastdds fastdds 152 responder
                       "responder.(answers_within_window|duplicate_same_answer)")
  row_add_conform_test(fastdds.merging fastdds fastdds 153 merging merging.waits_for_consent)
endif()
if(ROW_WITH_CYCLONEDDS AND ROW_WITH_FASTDDS)
  row_add_conform_test(cyclonedds_kit_fastdds_vehicle cyclonedds fastdds 154 responder
                       responder.keeps_out_of_granted_area)
  row_add_conform_test(fastdds_kit_cyclonedds_vehicle fastdds cyclonedds 155 merging
                       merging.reports_started_completed)
endif()
if(ROW_WITH_CYCLONEDDS)
  # The IUT that the kit starts holds none of the kit's descriptors (its DDS sockets above all).
  add_test(NAME conform_dds.iut_holds_no_kit_descriptor
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/netns-run ${CMAKE_CURRENT_SOURCE_DIR}/iut_descriptors.sh
                   $<TARGET_FILE:row> 160)
  set_tests_properties(conform_dds.iut_holds_no_kit_descriptor PROPERTIES LABELS "transport;conform;cyclonedds"
                       TIMEOUT 90 RESOURCE_LOCK dds)
endif()
