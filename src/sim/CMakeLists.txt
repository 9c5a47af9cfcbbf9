# row::sim: the in-process world with a manual clock, traffic generation, single-merge trials.
add_library(row_sim STATIC world.cpp traffic.cpp merge_trial.cpp failure_trial.cpp)
add_library(row::sim ALIAS row_sim)
target_link_libraries(row_sim PUBLIC row::host)
row_set_warnings(row_sim)
