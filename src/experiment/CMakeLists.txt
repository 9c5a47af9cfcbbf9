# row::experiment: the experiments of Section 5 (Fig 9, Fig 10) on the in-process world, a deterministic parallel
# runner, CSV, gnuplot scripts and the comparison with the paper.
find_package(Threads REQUIRED)
add_library(row_experiment STATIC runner.cpp statistics.cpp lane_change.cpp report.cpp trial_scenario.cpp failure.cpp
            calibration.cpp plots.cpp report_text.cpp)
add_library(row::experiment ALIAS row_experiment)
target_link_libraries(row_experiment PUBLIC row::sim PRIVATE Threads::Threads)
row_set_warnings(row_experiment)
