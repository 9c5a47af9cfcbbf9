# row::model: one test file per module.
row_add_test(test_params test_params.cpp LIBS row::model)
row_add_test(test_areas test_areas.cpp LIBS row::model)
row_add_test(test_gap_acceptance test_gap_acceptance.cpp LIBS row::model)
row_add_test(test_random test_random.cpp LIBS row::model)
