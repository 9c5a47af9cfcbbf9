# row::core: the right-of-way model, both strategies, the negotiation protocol and the vehicle logic.
# No DDS, no clock, no threads, no I/O: it builds and tests with Eigen alone. The fault-injection agents
# (src/faults) are part of it: they bend a Vehicle's decisions, so they obey the same rules.
add_library(row_core STATIC
  params.cpp areas.cpp gap_acceptance.cpp kinematics.cpp perception.cpp
  strategy_parts.cpp merging_base.cpp new_strategy.cpp fcfs.cpp vehicle.cpp referee.cpp
  ${PROJECT_SOURCE_DIR}/src/faults/fault_agent.cpp
  ${PROJECT_SOURCE_DIR}/src/faults/motion_faults.cpp
  ${PROJECT_SOURCE_DIR}/src/faults/answer_faults.cpp
  ${PROJECT_SOURCE_DIR}/src/faults/process_faults.cpp
  ${PROJECT_SOURCE_DIR}/src/protocol/messages.cpp
  ${PROJECT_SOURCE_DIR}/src/protocol/message_text.cpp
  ${PROJECT_SOURCE_DIR}/src/protocol/requester.cpp
  ${PROJECT_SOURCE_DIR}/src/protocol/responder.cpp)
add_library(row::core ALIAS row_core)
target_include_directories(row_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(row_core PUBLIC Eigen3::Eigen)
set_target_properties(row_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
row_set_warnings(row_core)
