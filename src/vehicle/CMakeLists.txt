# row::vehicle: one vehicle's logic: kinematics, perception, FCFS arbitration (Fig 11), both lane-change strategies
# (RSS and the paper's three stages), the Vehicle, the fault agent interface it is handed, and the referee. On
# row::protocol and row::model; no I/O, no clock, no threads (time is passed in).
add_library(row_vehicle STATIC kinematics.cpp perception.cpp strategy_parts.cpp merging_base.cpp new_strategy.cpp
  fcfs.cpp vehicle.cpp referee.cpp fault_agent.cpp)
add_library(row::vehicle ALIAS row_vehicle)
target_link_libraries(row_vehicle PUBLIC row::protocol Eigen3::Eigen)
set_target_properties(row_vehicle PROPERTIES POSITION_INDEPENDENT_CODE ON)
row_set_warnings(row_vehicle)
