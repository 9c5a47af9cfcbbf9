row_add_test(test_requester test_requester.cpp)
row_add_test(test_responder test_responder.cpp)
row_add_test(test_messages test_messages.cpp)
