# row::host: one test file per module.
row_add_test(test_vehicle_host test_vehicle_host.cpp LIBS row::host)
