# row::protocol: the negotiation protocol (docs/protocol.md): the messages, their text form, the requester's
# session and the responder, the validation of every sample, and the channel faults a receiver may see. On
# row::model only; no I/O, no clock, no threads.
add_library(row_protocol STATIC messages.cpp message_text.cpp requester.cpp responder.cpp validation.cpp
  channel_faults.cpp)
add_library(row::protocol ALIAS row_protocol)
target_link_libraries(row_protocol PUBLIC row::model)
set_target_properties(row_protocol PROPERTIES POSITION_INDEPENDENT_CODE ON)
row_set_warnings(row_protocol)
