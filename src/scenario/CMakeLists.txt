# row::scenario: scenario files (Protobuf text format, schema idl/row/scenario.proto) into the vehicles of a run.
find_package(Protobuf REQUIRED)
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/proto)
file(MAKE_DIRECTORY ${_gen}/row)
add_custom_command(
  OUTPUT ${_gen}/row/scenario.pb.cc ${_gen}/row/scenario.pb.h
  COMMAND protobuf::protoc --cpp_out=${_gen}/row -I ${PROJECT_SOURCE_DIR}/idl/row ${PROJECT_SOURCE_DIR}/idl/row/scenario.proto
  DEPENDS ${PROJECT_SOURCE_DIR}/idl/row/scenario.proto protobuf::protoc
  COMMENT "protoc idl/row/scenario.proto")
add_library(row_scenario_proto STATIC ${_gen}/row/scenario.pb.cc)
target_include_directories(row_scenario_proto PUBLIC $<BUILD_INTERFACE:${_gen}>)
target_link_libraries(row_scenario_proto PUBLIC protobuf::libprotobuf)
set_target_properties(row_scenario_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(row_scenario STATIC scenario.cpp scenario_parts.cpp)
add_library(row::scenario ALIAS row_scenario)
target_link_libraries(row_scenario PUBLIC row::sim PRIVATE row_scenario_proto row::io)
row_set_warnings(row_scenario)
