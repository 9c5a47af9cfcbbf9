row_add_test(test_strategy test_strategy.cpp)
