# row::protocol: one test file per module.
row_add_test(test_requester test_requester.cpp LIBS row::protocol)
row_add_test(test_responder test_responder.cpp LIBS row::protocol)
row_add_test(test_messages test_messages.cpp LIBS row::protocol)
row_add_test(test_validation test_validation.cpp LIBS row::protocol)
row_add_test(test_message_fields test_message_fields.cpp LIBS row::protocol)
