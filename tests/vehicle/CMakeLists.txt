# row::vehicle: one test file per module.
row_add_test(test_kinematics test_kinematics.cpp LIBS row::vehicle)
row_add_test(test_perception test_perception.cpp LIBS row::vehicle)
row_add_test(test_vehicle_map test_vehicle_map.cpp LIBS row::vehicle)
row_add_test(test_strategy test_strategy.cpp LIBS row::vehicle)
row_add_test(test_vehicle test_vehicle.cpp LIBS row::vehicle)
row_add_test(test_referee test_referee.cpp LIBS row::vehicle)
