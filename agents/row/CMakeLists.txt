# The `row` command: one binary, one source file per subcommand.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(row main.cpp cmd_areas.cpp cmd_simulate.cpp cmd_scenario.cpp cmd_vehicle.cpp cmd_fleet.cpp cmd_trace.cpp
  plan_options.cpp fleet_run.cpp children.cpp signals.cpp cmd_security.cpp cmd_experiment.cpp)
target_link_libraries(row PRIVATE row::fleet row::sim row::transport row::trace row::experiment CLI11::CLI11 nlohmann_json::nlohmann_json)
row_set_warnings(row)
