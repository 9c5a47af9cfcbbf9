row_add_test(test_lockstep test_lockstep.cpp LIBS row::fleet)
row_add_test(test_clock_master test_clock_master.cpp LIBS row::fleet)
row_add_test(test_inproc_run test_inproc_run.cpp LIBS row::fleet)
