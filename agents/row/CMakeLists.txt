# The `row` command: one binary, one source file per subcommand.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Hosts files (idl/row/hosts.proto): the split of a fleet over several hosts, a library of its own for its test.
find_package(Protobuf REQUIRED)
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/proto)
file(MAKE_DIRECTORY ${_gen}/row)
add_custom_command(OUTPUT ${_gen}/row/hosts.pb.cc ${_gen}/row/hosts.pb.h
  COMMAND protobuf::protoc --cpp_out=${_gen}/row -I ${PROJECT_SOURCE_DIR}/idl/row ${PROJECT_SOURCE_DIR}/idl/row/hosts.proto
  DEPENDS ${PROJECT_SOURCE_DIR}/idl/row/hosts.proto protobuf::protoc
  COMMENT "protoc idl/row/hosts.proto")
add_library(row_hosts_proto STATIC ${_gen}/row/hosts.pb.cc)
target_include_directories(row_hosts_proto PUBLIC ${_gen})
target_link_libraries(row_hosts_proto PUBLIC protobuf::libprotobuf)
add_library(row_hosts STATIC hosts_file.cpp)
target_include_directories(row_hosts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(row_hosts PUBLIC row::scenario PRIVATE row_hosts_proto row::transport_base row::io)
row_set_warnings(row_hosts)

add_executable(row main.cpp cmd_areas.cpp cmd_simulate.cpp cmd_scenario.cpp cmd_vehicle.cpp cmd_fleet.cpp cmd_trace.cpp
  plan_options.cpp option_checks.cpp fleet_run.cpp children.cpp signals.cpp cmd_security.cpp cmd_experiment.cpp cmd_calibrate.cpp
  cmd_conform.cpp)
target_link_libraries(row PRIVATE row_hosts row::fleet row::sim row::transport row::trace row::experiment row::conform row::security row::io CLI11::CLI11 nlohmann_json::nlohmann_json)
row_set_warnings(row)
if(ROW_WITH_FASTDDS)
  # The vehicles' Fast DDS participants ask the kernel for their thread id on every packet: `row` answers from a
  # per-thread cache (src/transport/fastdds/tid_cache.cpp).
  target_link_libraries(row PRIVATE row::fastdds_tid_cache)
endif()
# row bench (docs/performance.md): the measuring is in bench/ (row::bench).
target_sources(row PRIVATE cmd_bench.cpp)
target_link_libraries(row PRIVATE row::bench)
