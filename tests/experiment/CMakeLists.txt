# The experiments: runner and statistics (unit), determinism across thread counts, and a sample of Fig 9 trials
# run as fleets of processes over Cyclone DDS against their in-process outcomes.
row_add_test(test_experiment test_experiment.cpp LIBS row::experiment)
row_add_test(test_calibration test_calibration.cpp LIBS row::experiment)
row_add_test(test_plots test_plots.cpp LIBS row::experiment)

add_test(NAME experiment.same_csv_any_threads
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/same_csv.sh $<TARGET_FILE:row> ${CMAKE_COMMAND})
set_tests_properties(experiment.same_csv_any_threads PROPERTIES LABELS core TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "identical CSV files on 1 and 2 threads")

if(ROW_WITH_CYCLONEDDS)
  # Domain ids 130-139 are this directory's. Trials 17-23 at 1200 veh/h: every arm once or twice, a lane change
  # after several rejected requests (trial 21), about 250 simulated seconds in all; the 50-trial sample is a
  # documented command (docs/experiments.md), the first 10 trials alone hold 900 simulated seconds.
  add_test(NAME experiment.fleet_sample.cyclonedds
           COMMAND ${CMAKE_COMMAND} -E env FIRST=17
                   ${PROJECT_SOURCE_DIR}/scripts/netns-run ${CMAKE_CURRENT_SOURCE_DIR}/fleet_sample.sh $<TARGET_FILE:row>
                   130 24)
  set_tests_properties(experiment.fleet_sample.cyclonedds PROPERTIES LABELS "transport;fleet;cyclonedds"
                       TIMEOUT 1200 RESOURCE_LOCK dds PASS_REGULAR_EXPRESSION "same outcome in-process and over")
endif()

# `row experiment plot` on a CSV file it cannot parse: one line naming the file and the line, exit 1, nothing drawn.
add_test(NAME experiment.plot_refuses_a_bad_csv
         COMMAND ${CMAKE_COMMAND} -DROW=$<TARGET_FILE:row> -DCASE=path -DBAD=unused -DDIR=${CMAKE_CURRENT_BINARY_DIR}
                 "-DARGS=experiment|plot|--in|${CMAKE_CURRENT_SOURCE_DIR}/bad_csv" -DCODE=1
                 "-DREASON=^row experiment: .*/bad_csv/fig9\\.csv: line 1: the header is not strategy,[^\n]*\n$"
                 -P ${PROJECT_SOURCE_DIR}/tests/trace/check_bad_file.cmake)
set_tests_properties(experiment.plot_refuses_a_bad_csv PROPERTIES LABELS core TIMEOUT 60)
