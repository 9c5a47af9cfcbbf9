row_add_test(test_world test_world.cpp LIBS row::sim)
row_add_test(test_traffic test_traffic.cpp LIBS row::sim)
row_add_test(test_merge_trial test_merge_trial.cpp LIBS row::sim)
row_add_test(test_failure_trial test_failure_trial.cpp LIBS row::sim)
