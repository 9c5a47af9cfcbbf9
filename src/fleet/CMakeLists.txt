# row::fleet: lockstep over a transport (vehicle runner, clock master, step observer). No vendor code.
add_library(row_fleet STATIC lockstep.cpp vehicle_runner.cpp clock_master.cpp step_observer.cpp lockstep_supervisor.cpp inproc_run.cpp
  run_judge.cpp foreign_run.cpp)
add_library(row::fleet ALIAS row_fleet)
target_link_libraries(row_fleet PUBLIC row::scenario row::host row::transport)
row_set_warnings(row_fleet)
