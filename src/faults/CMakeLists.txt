# row::faults: the fault-injection agents (docs/faults.md), built from a vehicle's FaultSetup and handed to the
# Vehicle through row::vehicle's FaultAgent interface. No I/O: a crash or a freeze is carried out by the runner.
add_library(row_faults STATIC fault_agents.cpp answer_faults.cpp motion_faults.cpp process_faults.cpp)
add_library(row::faults ALIAS row_faults)
target_link_libraries(row_faults PUBLIC row::vehicle)
set_target_properties(row_faults PROPERTIES POSITION_INDEPENDENT_CODE ON)
row_set_warnings(row_faults)

