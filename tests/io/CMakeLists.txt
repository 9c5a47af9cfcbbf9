# row::io: one test file per module (the reading side is tested with the trace reader, tests/trace).
row_add_test(test_output_file test_output_file.cpp LIBS row::io)
