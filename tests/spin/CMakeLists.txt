# The spin model of the negotiation protocol (docs/protocol.md, "The model"). Every check runs spin -a and pan in a
# folder of its own under this build folder; nothing is generated in the source tree.
find_program(ROW_SPIN spin)
find_program(ROW_PAN_CC NAMES cc gcc clang)
if(NOT ROW_SPIN OR NOT ROW_PAN_CC)
  message(STATUS "spin or a C compiler not found: the model checks are not registered")
  return()
endif()

set(ROW_MODEL ${CMAKE_CURRENT_SOURCE_DIR}/negotiation.pml)

# Fault bounds of each check (see negotiation.pml): the channel alone, the environment alone, and a mix.
set(ROW_MODEL_CHANNEL -DMAX_LOSS=2 -DMAX_DUP=1 -DMAX_DELAY=1 -DMAX_STREAM_LOSS=0 -DMAX_GAP_LOSS=0 -DMAX_F2_MOVES=0)
set(ROW_MODEL_ENVIRONMENT -DMAX_LOSS=0 -DMAX_DUP=0 -DMAX_DELAY=0 -DMAX_STREAM_LOSS=1 -DMAX_GAP_LOSS=1 -DMAX_F2_MOVES=1)
set(ROW_MODEL_MIXED -DMAX_LOSS=1 -DMAX_DUP=0 -DMAX_DELAY=1 -DMAX_STREAM_LOSS=1 -DMAX_GAP_LOSS=0 -DMAX_F2_MOVES=1)

# row_model_check(<name> EXPECT pass|violation [PROPERTY <assertion tag>] DEFINES <-D...>...)
function(row_model_check name)
  cmake_parse_arguments(ARG "" "EXPECT;PROPERTY" "DEFINES" ${ARGN})
  string(REPLACE ";" "\\;" defines "${ARG_DEFINES}")
  set(args -DSPIN=${ROW_SPIN} -DPAN_CC=${ROW_PAN_CC} -DMODEL=${ROW_MODEL}
           -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${name} -DEXPECT=${ARG_EXPECT} "-DDEFINES=${defines}")
  if(ARG_PROPERTY)
    list(APPEND args -DPROPERTY=${ARG_PROPERTY})
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${args} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_spin.cmake)
  set_tests_properties(${name} PROPERTIES LABELS model TIMEOUT 300)
endfunction()

# The model as implemented (a busy reject does not refuse f2: -DBUSY_RETRY, src/vehicle/new_strategy.cpp): every
# property holds, the FCFS winner's P5b included.
row_model_check(model_protocol_channel EXPECT pass DEFINES ${ROW_MODEL_CHANNEL} -DBUSY_RETRY -DCHECK_P5B)
row_model_check(model_protocol_environment EXPECT pass DEFINES ${ROW_MODEL_ENVIRONMENT} -DBUSY_RETRY)
row_model_check(model_protocol_mixed EXPECT pass DEFINES ${ROW_MODEL_MIXED} -DBUSY_RETRY -DCHECK_P5B)
row_model_check(model_protocol_give_up EXPECT pass DEFINES ${ROW_MODEL_CHANNEL} -DBUSY_RETRY -DGIVE_UP=6)

# Deliberately broken variants: the check passes only if spin finds the named property violated.
row_model_check(model_broken_acquiesce EXPECT violation PROPERTY P3_acquiesce_fresh
                DEFINES ${ROW_MODEL_MIXED} -DBROKEN_ACQUIESCE)
row_model_check(model_broken_busy EXPECT violation PROPERTY P1_one_owner DEFINES ${ROW_MODEL_CHANNEL} -DBROKEN_BUSY)
row_model_check(model_broken_tie EXPECT violation PROPERTY P5_fcfs DEFINES ${ROW_MODEL_CHANNEL} -DBROKEN_TIE -DNO_P1)
row_model_check(model_broken_tie_two_owners EXPECT violation PROPERTY P1_one_owner
                DEFINES ${ROW_MODEL_CHANNEL} -DBROKEN_TIE)
row_model_check(model_broken_recheck EXPECT violation PROPERTY P2_consent_no_forbidden
                DEFINES ${ROW_MODEL_ENVIRONMENT} -DBROKEN_RECHECK)

# The implementation before the model's first finding (a busy reject refused f2 for good): the FCFS winner can
# be shut out.
row_model_check(model_broken_busy_refusal EXPECT violation PROPERTY P5b_fcfs_winner
                DEFINES ${ROW_MODEL_CHANNEL} -DCHECK_P5B)

# P6 (CHECK_P6): no entry into the area of an f2 that decided against the request, whatever of its answer arrived:
# protocol version 2's goal (issue 21). Version 1 keeps it only on a channel that neither loses nor delays a
# response and with a responder that answers in words: each check names one way it breaks.
set(ROW_MODEL_LOSSLESS -DMAX_LOSS=0 -DMAX_DUP=1 -DMAX_DELAY=0 -DMAX_STREAM_LOSS=1 -DMAX_GAP_LOSS=1 -DMAX_F2_MOVES=0)
row_model_check(model_v1_p6_holds_without_loss_and_silence EXPECT pass
                DEFINES ${ROW_MODEL_LOSSLESS} -DBUSY_RETRY -DNO_SILENT -DCHECK_P6 -DCHECK_P5B)
# A reject lost or late past the window becomes acquiescence (the silence rule).
row_model_check(model_v1_lost_reject_becomes_acquiescence EXPECT violation PROPERTY P6_no_entry_after_refusal
                DEFINES ${ROW_MODEL_CHANNEL} -DBUSY_RETRY -DNO_SILENT -DCHECK_P6)
# A silent consent to one requester reads as consent to the other too (an implicit answer is addressed to nobody).
row_model_check(model_v1_implicit_consent_is_addressed_to_nobody EXPECT violation PROPERTY P6_no_entry_after_refusal
                DEFINES -DMAX_LOSS=0 -DMAX_DUP=0 -DMAX_DELAY=0 -DMAX_STREAM_LOSS=0 -DMAX_GAP_LOSS=0 -DMAX_F2_MOVES=0
                        -DBUSY_RETRY -DCHECK_P6)

# -DV2: a sketch of protocol version 2's recoverable answers (negotiation.pml's header): f2's state echoes its answer
# to each open request and its grant holder; a requester whose response is lost takes the echo; no implicit answer
# from motion; silence is never acquiescence. Every property, P6 included, holds under each fault set; and an entry
# is still reachable (the properties are not kept by nobody ever moving).
row_model_check(model_v2_channel EXPECT pass DEFINES ${ROW_MODEL_CHANNEL} -DBUSY_RETRY -DV2 -DCHECK_P6 -DCHECK_P5B)
row_model_check(model_v2_environment EXPECT pass DEFINES ${ROW_MODEL_ENVIRONMENT} -DBUSY_RETRY -DV2 -DCHECK_P6)
row_model_check(model_v2_mixed EXPECT pass DEFINES ${ROW_MODEL_MIXED} -DBUSY_RETRY -DV2 -DCHECK_P6 -DCHECK_P5B)
row_model_check(model_v2_entry_reachable EXPECT violation PROPERTY Nobody_ever_enters
                DEFINES ${ROW_MODEL_CHANNEL} -DBUSY_RETRY -DV2 -DCHECK_ENTRY_REACHABLE)
